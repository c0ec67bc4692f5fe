cmake_minimum_required(VERSION 3.25)
project(LightField VERSION 0.1.0 DESCRIPTION "Real-time all-in-focus light field rendering" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LF_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(LF_BUILD_TESTS "Build the Catch2 test suite" ON)
option(LF_BUILD_TOOLS "Build the lightfield command line" ON)
# Core/Assert.hpp: on in Debug builds and in any build with the tests, so the suite runs with them.
if(LF_BUILD_TESTS OR CMAKE_BUILD_TYPE STREQUAL "Debug")
    set(lf_assertions_default ON)
else()
    set(lf_assertions_default OFF)
endif()
option(LF_ASSERTIONS "Check the library's internal invariants (LF_ASSERT); a failure throws an internal error"
       ${lf_assertions_default})
option(LF_BUILD_FUZZERS "Build the libFuzzer targets with ASan/UBSan (clang; Tests/Fuzz, scripts/fuzz.sh)" OFF)

include(GNUInstallDirs)
if(LF_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "LF_BUILD_FUZZERS needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    # Every library the fuzz target links is instrumented: coverage for libFuzzer, and the sanitizers.
    add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
    # The libFuzzer convention: the .lfa reader then accepts any checksum, so mutations reach the checks
    # behind the CRCs and the decoder (Source/Asset/Lfa/LfaCompression.hpp). Never set in a release build.
    add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()
include(cmake/LightFieldWarnings.cmake)
include(cmake/LightFieldShaders.cmake)

find_package(Threads REQUIRED)
find_package(Vulkan REQUIRED COMPONENTS glslangValidator)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_subdirectory(Shaders)
add_subdirectory(Source)
add_subdirectory(Plugin)
if(LF_BUILD_TOOLS)
    add_subdirectory(Samples)
    add_subdirectory(Content)
endif()

if(LF_BUILD_TESTS)
    enable_testing()
    add_subdirectory(Tests)
endif()
if(LF_BUILD_FUZZERS)
    add_subdirectory(Tests/Fuzz)
endif()

include(cmake/LightFieldInstall.cmake)
