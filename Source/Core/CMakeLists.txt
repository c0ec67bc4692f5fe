# Core: errors, images, grid geometry, image files, metrics, progress on stderr, plots rasterised to images.
# Depends on nothing else in the project.
add_library(lf_core STATIC
    Error.hpp Assert.hpp
    Image.hpp Image.cpp
    Grid.hpp Grid.cpp
    ViewDisparity.hpp
    ImageIO.hpp ImageIO.cpp
    Metrics.hpp Metrics.cpp
    Progress.hpp
    CpuTime.hpp CpuTime.cpp
    ProgressBar.hpp ProgressBar.cpp
    PlotFont.hpp PlotFont.cpp
    PlotCanvas.hpp PlotCanvas.cpp
    PlotAxes.hpp PlotAxes.cpp
    PlotLines.hpp PlotLines.cpp
    PlotScatter.hpp PlotScatter.cpp
)
add_library(LightField::Core ALIAS lf_core)
target_include_directories(lf_core PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/Source>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lightfield>)
target_link_libraries(lf_core PUBLIC glm::glm Threads::Threads PRIVATE PkgConfig::STB)
# LF_ASSERT (Core/Assert.hpp) checks the library's invariants where LF_ASSERTIONS is on; public, so every
# library and test sees the same setting.
target_compile_definitions(lf_core PUBLIC LF_ASSERTIONS=$<BOOL:${LF_ASSERTIONS}>)
lf_set_warnings(lf_core)
