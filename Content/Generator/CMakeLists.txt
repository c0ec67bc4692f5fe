# lf-scene-content: the generator of the project's glTF scenes (depth_study.glb, gallery.gltf).
add_executable(lf-scene-content Main.cpp Scenes.hpp DepthStudyScene.cpp StillLifeScene.cpp GalleryScene.cpp Textures.hpp Textures.cpp)
target_link_libraries(lf-scene-content PRIVATE lf_scene)
target_include_directories(lf-scene-content PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
lf_set_warnings(lf-scene-content)
