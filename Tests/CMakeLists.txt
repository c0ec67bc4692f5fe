# Catch2 v2 test executables, one per module, registered with CTest test case by test case.
find_package(Catch2 2.13 CONFIG REQUIRED)
include(Catch)

add_library(lf_test_main STATIC TestMain.cpp)
target_link_libraries(lf_test_main PUBLIC Catch2::Catch2)

# lf_add_test(NAME SOURCES a.cpp b.cpp LIBRARIES lf_core ...)
function(lf_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE lf_test_main ${ARG_LIBRARIES})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/Tests)
    target_compile_definitions(${name} PRIVATE
        LF_SHARED_DATASETS="${PROJECT_SOURCE_DIR}/../shared/datasets"
        LF_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp")
    lf_set_warnings(${name})
    catch_discover_tests(${name} PROPERTIES TIMEOUT 600)
endfunction()

file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)
foreach(module Core Asset Codec Gpu Render Scene Display Cook Plugin Tools)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
        add_subdirectory(${module})
    endif()
endforeach()
