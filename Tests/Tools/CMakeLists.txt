# Tests of the lightfield tool. Most run the real binary (LF_TOOL_PATH) so they check what users get:
# exit status, the single error line, the files written.
if(NOT TARGET lightfield)
    return()
endif()
lf_add_test(lf_tests_tools
    SOURCES CommandLineTests.cpp CliErrorTests.cpp CliCommandTests.cpp CaptureCliTests.cpp BenchDecodeTests.cpp BenchTests.cpp QuiltCliTests.cpp
    LIBRARIES lf_tools_cli lf_asset lf_video_file nlohmann_json::nlohmann_json)
target_include_directories(lf_tests_tools PRIVATE ${PROJECT_SOURCE_DIR}/Source)
target_compile_definitions(lf_tests_tools PRIVATE LF_TOOL_PATH="$<TARGET_FILE:lightfield>")
add_dependencies(lf_tests_tools lightfield)
# The benchmark's end-to-end test runs on the build-time content (Content/CMakeLists.txt).
target_compile_definitions(lf_tests_tools PRIVATE LF_CONTENT_LAYERED="${LF_CONTENT_DIR}/layered")
add_dependencies(lf_tests_tools lf_content)

# Install + find_package from a separate project (about 20-40 s on 2 cores). Needs a complete build, as
# any install does: run it after building `all`.
add_test(NAME lf_install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Consumer
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/test-tmp/install-consumer -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallConsumerTest.cmake)
# Generous: it configures and builds a whole external project, slow on a loaded 2-core machine.
set_tests_properties(lf_install_consumer PROPERTIES TIMEOUT 600 LABELS install)
