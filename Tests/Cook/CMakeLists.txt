# The cooker on small synthetic grids: determinism, decoding back, focus maps, settings.
lf_add_test(lf_tests_cook
    SOURCES CookTests.cpp
    LIBRARIES lf_cook)

# lightfield cook / info / extract / render on .lfa files, through the real binary.
if(TARGET lightfield)
    lf_add_test(lf_tests_cook_cli
        SOURCES CookCliTests.cpp
        LIBRARIES lf_asset lf_lfa)
    target_compile_definitions(lf_tests_cook_cli PRIVATE LF_TOOL_PATH="$<TARGET_FILE:lightfield>")
    add_dependencies(lf_tests_cook_cli lightfield)
endif()
