# lightfield-scene: the glTF sample scene host (docs/scene-host.md). Its own rendering is lf_scene; light
# fields are drawn by the render-graph node through its public API (NodeLightFieldPass.cpp behind the
# LightFieldPass.hpp seam); cooked .lfa assets are the node's LfaAssetSource.
# Its options are declared with CommandLine (lf_command_line), its progress bar is Core's.

add_library(lf_scene_host STATIC
    CameraPath.hpp CameraPath.cpp
    FrameTimings.hpp FrameTimings.cpp
    PlacedAssets.hpp PlacedAssets.inl PlacedAssets.cpp
    LightFieldPass.hpp
    NodeLightFieldPass.cpp
    SceneHost.hpp SceneHost.cpp
    QuiltFrames.hpp QuiltFrames.cpp
    QuiltHost.hpp QuiltHost.cpp
    ToolError.hpp
    GeneratedPaths.hpp GeneratedPaths.cpp
    ProxyCoverage.hpp ProxyCoverage.cpp
    InSceneTruth.hpp InSceneTruth.cpp
    PathEvaluation.hpp PathEvaluation.cpp
    EvaluationReport.hpp EvaluationReport.cpp
)
target_include_directories(lf_scene_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lf_scene_host PUBLIC lf_scene lf_display lf_node lf_node_lfa lf_command_line PRIVATE lf_video_file nlohmann_json::nlohmann_json)
lf_set_warnings(lf_scene_host)

add_executable(lightfield-scene Main.cpp)
target_link_libraries(lightfield-scene PRIVATE lf_scene_host)
lf_set_warnings(lightfield-scene)
add_executable(lightfield-scene-eval EvaluateMain.cpp)
target_link_libraries(lightfield-scene-eval PRIVATE lf_scene_host nlohmann_json::nlohmann_json)
lf_set_warnings(lightfield-scene-eval)
install(TARGETS lightfield-scene lightfield-scene-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
