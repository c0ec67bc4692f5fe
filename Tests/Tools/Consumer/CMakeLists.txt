# A project outside the tree that uses an installed LightField, the way an engine integration would.
cmake_minimum_required(VERSION 3.25)
project(LightFieldConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(LightField 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE LightField::Render LightField::Asset)
