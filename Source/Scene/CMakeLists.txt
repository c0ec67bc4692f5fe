# Scene: glTF 2.0 loading (tinygltf), a small Vulkan rasteriser, and the synthetic light field capture of
# thesis §3.7. Shared by the sample scene host (Samples/SceneHost) and `lightfield capture`.
# Depends on Core, Asset and Gpu.
find_package(TinyGLTF CONFIG REQUIRED)

file(GLOB LF_SCENE_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/*.vert
     ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/*.frag)
lf_add_shader_library(TARGET lf_scene_shaders SOURCES ${LF_SCENE_SHADERS}
                      INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/Shaders/include)

add_library(lf_scene STATIC
    SceneModel.hpp
    SceneAnimation.hpp SceneAnimation.cpp
    GltfPreflight.hpp GltfPreflight.cpp
    GltfAccessors.hpp GltfAccessors.cpp
    GltfLoader.hpp GltfLoader.cpp
    LightFieldExtension.hpp LightFieldExtension.cpp
    Camera.hpp Camera.cpp
    RenderTarget.hpp RenderTarget.cpp
    SceneResources.hpp SceneResources.cpp
    SceneRasteriser.hpp SceneRasteriser.cpp
    GltfBuilder.hpp GltfBuilder.cpp
    MeshShapes.hpp MeshShapes.cpp
    CaptureGrid.hpp CaptureGrid.cpp
    CaptureFiles.hpp CaptureFiles.cpp
    DepthWarp.hpp DepthWarp.cpp
    Capture.hpp Capture.cpp
    SceneClipping.hpp SceneClipping.cpp
    JsonFile.hpp JsonFile.cpp
    CaptureVisibility.hpp CaptureVisibility.cpp
    PlacedSource.hpp PlacedSource.cpp
)
add_library(LightField::Scene ALIAS lf_scene)
target_link_libraries(lf_scene PUBLIC lf_core lf_asset lf_gpu
                               PRIVATE lf_scene_shaders TinyGLTF::TinyGLTF PkgConfig::STB nlohmann_json::nlohmann_json)
lf_set_warnings(lf_scene)
