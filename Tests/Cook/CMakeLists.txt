# The cooker on small synthetic grids: determinism, decoding back, focus maps, settings.
lf_add_test(lf_tests_cook
    SOURCES CookTests.cpp CookShardTests.cpp QualitySearchTests.cpp QualityChoiceTests.cpp ViewDisparityCookTests.cpp
    LIBRARIES lf_cook)

# lightfield cook / info / extract / render on .lfa files, through the real binary.
if(TARGET lightfield)
    lf_add_test(lf_tests_cook_cli
        SOURCES CookCliTests.cpp
        LIBRARIES lf_asset lf_lfa)
    target_compile_definitions(lf_tests_cook_cli PRIVATE LF_TOOL_PATH="$<TARGET_FILE:lightfield>")
    add_dependencies(lf_tests_cook_cli lightfield)
endif()

# lightfield_cook() in a separate project: cooks, then re-cooks only on an input or setting change.
if(TARGET lightfield)
    add_test(NAME lf_cook_cmake_function
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:lightfield>
                     -DMODULE=${PROJECT_SOURCE_DIR}/cmake/LightFieldCook.cmake
                     -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/CookProject
                     -DWORK_DIR=${CMAKE_BINARY_DIR}/test-tmp/cook-function -DGENERATOR=${CMAKE_GENERATOR}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/CookFunctionTest.cmake)
    set_tests_properties(lf_cook_cmake_function PROPERTIES TIMEOUT 600)
    # lightfield_cook(... SHARDS 4): shards in parallel, the merge equal to an unsharded cook, and a changed
    # view re-cooking only its shard.
    add_test(NAME lf_cook_cmake_function_shards
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:lightfield>
                     -DMODULE=${PROJECT_SOURCE_DIR}/cmake/LightFieldCook.cmake
                     -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/CookProject
                     -DWORK_DIR=${CMAKE_BINARY_DIR}/test-tmp/cook-function-shards -DGENERATOR=${CMAKE_GENERATOR}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/CookShardsFunctionTest.cmake)
    set_tests_properties(lf_cook_cmake_function_shards PROPERTIES TIMEOUT 600)
endif()
