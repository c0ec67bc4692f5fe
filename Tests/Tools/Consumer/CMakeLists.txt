# A project outside the tree that uses an installed LightField the way an engine integration would: it finds
# the package, generates a small light field with the installed tool, cooks it at build time with
# lightfield_cook() (sharded), and builds two programs that render a frame from the cooked asset, one
# through the C ABI and one through the C++ API. Driven by Tests/Tools/InstallConsumerTest.cmake.
cmake_minimum_required(VERSION 3.25)
project(LightFieldConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(LightField 0.1 REQUIRED)
get_target_property(tool LightField::lightfield LOCATION)
message(STATUS "lightfield_cook() cooks with ${tool}") # the test checks it is the installed tool

set(views ${CMAKE_BINARY_DIR}/layered)
add_custom_command(OUTPUT ${views}/lightfield.json
                   COMMAND LightField::lightfield synth ${views} --scene layered --grid 4x4 --size 64x64
                   COMMENT "Generating a 4 x 4 light field with the installed tool"
                   VERBATIM)
lightfield_cook(TARGET consumer_asset ALL INPUT ${views} OUTPUT ${CMAKE_BINARY_DIR}/layered.lfa
                FOCUS_MAPS FOCUS_MAP_SCALE 1/2 DEPENDS ${views}/lightfield.json)

# The C++ API: the node's .lfa source, the hostless runner, the cooker's decoder and the CPU renderer.
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE LightField::NodeLfa LightField::Runner LightField::Cook)

# The C ABI: liblightfield.so only.
add_executable(consumer_c consumer_c.c)
target_link_libraries(consumer_c PRIVATE LightField::CApi)
