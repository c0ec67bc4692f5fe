lf_add_test(lf_tests_node
    SOURCES NodeFixtures.hpp NodeConsistencyTests.cpp NodeGeometryTests.cpp NodeGoldenTests.cpp NodeExecuteTests.cpp
             NodePassTimestampTests.cpp NodeStreamingTests.cpp NodePlanTests.cpp NodeDepthRangeTests.cpp NodeMultiViewTests.cpp
             NodeCoverageBench.cpp NodeScreenBoundsTests.cpp NodeApertureTests.cpp
             NodeViewLevelTests.cpp NodeTemporalPriorTests.cpp NodeColourHistoryTests.cpp NodeViewSelectionTests.cpp
             NodeViewDisparityTests.cpp
    LIBRARIES lf_runner lf_asset lf_display $<TARGET_NAME_IF_EXISTS:lf_node_lfa>)
if(TARGET lf_node_lfa)
    target_sources(lf_tests_node PRIVATE NodeLfaTests.cpp)
endif()
target_compile_definitions(lf_tests_node PRIVATE LF_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/Tests/Data/golden")

# Must-show 6 and the C ABI end to end: a test program written in C against lightfield.h, on a small light
# field folder the tool generates at build time.
if(TARGET lightfield AND TARGET lf_c_api)
    set(lf_c_api_content ${CMAKE_CURRENT_BINARY_DIR}/c-api-layered)
    add_custom_command(
        OUTPUT ${lf_c_api_content}/lightfield.json
        COMMAND $<TARGET_FILE:lightfield> synth ${lf_c_api_content} --scene layered --grid 3x3 --size 64x64
        DEPENDS lightfield
        COMMENT "Generating the C ABI test's light field"
        VERBATIM)
    set(lf_c_api_lfa ${CMAKE_CURRENT_BINARY_DIR}/c-api-layered.lfa)
    add_custom_command(
        OUTPUT ${lf_c_api_lfa}
        COMMAND $<TARGET_FILE:lightfield> cook ${lf_c_api_content} ${lf_c_api_lfa} --focus-maps
        DEPENDS lightfield ${lf_c_api_content}/lightfield.json
        COMMENT "Cooking the C ABI test's light field with focus maps"
        VERBATIM)
    add_custom_target(lf_c_api_test_content ALL DEPENDS ${lf_c_api_content}/lightfield.json ${lf_c_api_lfa})
    add_executable(lf_c_api_test CApiTest.c)
    set_target_properties(lf_c_api_test PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
    target_compile_options(lf_c_api_test PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${LF_WERROR}>:-Werror>)
    target_link_libraries(lf_c_api_test PRIVATE lf_c_api)
    add_dependencies(lf_c_api_test lf_c_api_test_content)
    add_test(NAME lf_c_api_test COMMAND lf_c_api_test ${lf_c_api_content} ${lf_c_api_lfa} ${CMAKE_BINARY_DIR}/test-tmp)
    # 54 s on a quiet 2-core machine, near 300 s when the machine is shared: the Catch2 tests' 600 s.
    set_tests_properties(lf_c_api_test PROPERTIES TIMEOUT 600)
endif()
