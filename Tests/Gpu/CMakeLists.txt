# GPU tests: run on the CPU device (lavapipe) with validation on; any validation error fails the test.
file(GLOB LF_GPU_TEST_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp)
lf_add_shader_library(TARGET lf_gpu_test_shaders SOURCES ${LF_GPU_TEST_SHADERS}
                      INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/include)
# A library without shaders must still build and answer look-ups (Shaders/ starts out empty).
lf_add_shader_library(TARGET lf_gpu_test_no_shaders)

lf_add_test(lf_tests_gpu
    SOURCES
        GpuTestSupport.hpp
        ContextTests.cpp
        DeviceSelectionTests.cpp
        ResourceTests.cpp
        UploadRingTests.cpp
        PipelineTests.cpp
        DescriptorArenaTests.cpp
        TimestampTests.cpp
        AdoptTests.cpp
        ShaderLibraryTests.cpp
    LIBRARIES lf_gpu lf_gpu_test_shaders lf_gpu_test_no_shaders)
