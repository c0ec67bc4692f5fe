# Display: light fields on multi-view 3D displays (thesis chapter 4, DESIGN §7): quilts and device presets,
# the display camera model, the lenticular interleave (GPU pass + CPU reference), the autofocus of the
# zero-parallax plane and the ghost width. Depends on Core, Gpu and Render.
file(GLOB LF_DISPLAY_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/*.comp)
lf_add_shader_library(TARGET lf_display_shaders SOURCES ${LF_DISPLAY_SHADERS}
                      INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/include)

add_library(lf_display STATIC
    QuiltLayout.hpp QuiltLayout.cpp
    DisplayPresets.hpp DisplayPresets.cpp
    DisplayCamera.hpp DisplayCamera.cpp
    DisplayRig.hpp DisplayRig.cpp
    QuiltCompose.hpp QuiltCompose.cpp
    DisplayViews.hpp DisplayViews.cpp
    Calibration.hpp Calibration.cpp
    Interleave.hpp Interleave.cpp
    GpuInterleave.hpp GpuInterleave.cpp
    GhostWidth.hpp GhostWidth.cpp
    EdgeEnergyFocus.hpp EdgeEnergyFocus.cpp
    FocusPoint.hpp FocusPoint.cpp
    Autofocus.hpp Autofocus.cpp
    QuiltMaker.hpp QuiltMaker.cpp
    QuiltPath.hpp QuiltPath.cpp
)
add_library(LightField::Display ALIAS lf_display)
target_link_libraries(lf_display PUBLIC lf_core lf_gpu lf_render lf_display_shaders
                                 PRIVATE nlohmann_json::nlohmann_json)
lf_set_warnings(lf_display)
# The CPU reference must round like the shader's `precise` arithmetic: no contraction into fused multiply-adds.
set_source_files_properties(Interleave.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
