# Placeholder: the shader build (glslang -> SPIR-V -> embedded) is defined in cmake/LightFieldShaders.cmake.
