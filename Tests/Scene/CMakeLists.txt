lf_add_test(lf_tests_scene
    SOURCES
        SceneFixtures.hpp
        LoaderTests.cpp
        BadInputTests.cpp
        RasteriserTests.cpp
        CaptureTests.cpp
        DepthWarpTests.cpp
        HostTests.cpp
    LIBRARIES lf_scene lf_scene_host nlohmann_json::nlohmann_json)
target_compile_definitions(lf_tests_scene PRIVATE LF_TEST_DATA="${PROJECT_SOURCE_DIR}/Tests/Data")

# Issue 6 must-show 1, end to end on the build's own content: the captured depth_study light field, cooked
# by lightfield_cook(), drawn by the node through a window proxy at the capture's three on-plane and three
# off-plane ground-truth poses; exits 3 when a pose misses its PSNR goal (35 dB on, 30 dB off the plane).
# About 20 s on lavapipe; needs the content of `all`.
if(TARGET lightfield-scene-eval AND TARGET lf_content_depth_study_lfa)
    add_test(NAME lf_scene_end_to_end
             COMMAND lightfield-scene-eval ${LF_CONTENT_DIR}/scenes/depth_study_capture
                     --asset ${LF_CONTENT_DIR}/scenes/depth_study.lfa
                     --json ${CMAKE_BINARY_DIR}/scene-end-to-end.json)
    set_tests_properties(lf_scene_end_to_end PROPERTIES TIMEOUT 300 LABELS "scene;end-to-end"
                         ENVIRONMENT "LF_DEVICE=cpu")
endif()
