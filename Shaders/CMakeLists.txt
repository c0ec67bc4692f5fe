# The renderer's compute shaders, compiled to SPIR-V at build time and embedded in lf_shaders.
# Shaders/include holds headers shared by GLSL and C++ (constants, push-constant structs).
# Look-up by file stem: lf::shaders::lf_shaders::spirv("focus_scan") from "lf_shaders/Shaders.hpp".
file(GLOB LF_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
lf_add_shader_library(TARGET lf_shaders SOURCES ${LF_SHADER_SOURCES} INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_library(LightField::Shaders ALIAS lf_shaders)
