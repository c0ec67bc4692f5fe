# Render: the focus-map method. CPU reference here; GPU passes in Gpu*.cpp with shaders in Shaders/.
add_library(lf_render STATIC
    FocusSettings.hpp FocusSettings.cpp
    FocusOptionNames.hpp FocusOptionNames.cpp
    Renderer.hpp
    BlockPattern.hpp
    FocusRangeEstimate.hpp FocusRangeEstimate.cpp
    ParallelFor.hpp
    ColourSpace.hpp Dispersion.hpp ScanKernel.hpp ShaderEnumChecks.hpp
    ScanSettings.hpp ScanSettings.cpp
    CpuSampling.hpp CpuSampling.cpp
    CpuFocusScan.hpp CpuFocusScan.cpp
    MapFilters.hpp MapFilters.cpp
    DepthOfFieldBlur.hpp DepthOfFieldBlur.cpp
    CpuRenderer.hpp CpuRenderer.cpp
    Evaluation.hpp Evaluation.cpp
    BackendComparison.hpp BackendComparison.cpp
)
add_library(LightField::Render ALIAS lf_render)
target_link_libraries(lf_render PUBLIC lf_core)
lf_set_warnings(lf_render)

# The GPU implementation of the same method.
target_sources(lf_render PRIVATE
    GpuPasses.hpp GpuPasses.cpp
    GpuMapFilters.hpp GpuMapFilters.cpp
    GpuDepthOfField.hpp GpuDepthOfField.cpp
    GpuRenderer.hpp GpuRenderer.cpp)
target_link_libraries(lf_render PUBLIC lf_gpu lf_shaders)
