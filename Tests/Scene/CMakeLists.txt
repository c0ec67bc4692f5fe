lf_add_test(lf_tests_scene
    SOURCES
        SceneFixtures.hpp
        LoaderTests.cpp
        BadInputTests.cpp
        RasteriserTests.cpp
        CaptureTests.cpp
        DepthWarpTests.cpp
        HostTests.cpp
        HostQuiltTests.cpp
        GroundTruthTests.cpp
        EvaluationTests.cpp
    LIBRARIES lf_scene lf_scene_host nlohmann_json::nlohmann_json)
target_compile_definitions(lf_tests_scene PRIVATE LF_TEST_DATA="${PROJECT_SOURCE_DIR}/Tests/Data"
    LF_CONTENT_SCENES="${LF_CONTENT_DIR}/scenes")

# The in-scene evaluation (issue 11 item 5, issue 12 item 1) on the build's own content: lightfield-scene-eval
# renders the evaluation scenes along generated camera paths (128 x 128; the window's two paths 6 frames each,
# the box's orbit at its 24 fps) with the light field drawn by the node and its captured scene rasterised in
# place, and exits 3 when a --require goal is missed (about 20 s and 60 s on lavapipe; docs/benchmarks.md
# has the window's 24 fps runs). The *_TODAY goals are what the
# renderer achieves today, a little below the figures of these very runs (docs/benchmarks.md, "before"), so a
# regression fails. The *_GOAL lists are issue 11's must-shows: once the renderer meets one, use it in the
# add_test below instead of (or beside) today's.
if(TARGET lightfield-scene-eval AND TARGET lf_scene_content AND TARGET lf_content_depth_study_lfa)
    set(LF_EVAL_OUT ${CMAKE_BINARY_DIR}/scene-eval)
    set(LF_EVAL_ARGS --size 128x128 --fps 1.25 --plots ${LF_EVAL_OUT})
    # Must-show 2: the window along the dolly and the sweep, over the pixels some grid view saw.
    # (Today at this size, with the node's defaults, four footprint rays a pixel among them, against the truth at
    # its default 8 x 8 samples a pixel (session 10; docs/scene-host.md "How many samples the truth needs"):
    # dolly 41.17 / 37.87 dB, +5.20 dB over the blend; sweep 40.74 / 39.98, +7.75 dB. Against session 9's 3 x 3
    # truth, the same frames: 37.57 / 36.13, +3.84; 38.11 / 37.04, +5.79. The goals are met, so the test asserts
    # them too. Session 11: the rectangle lost its pixel of slack and starts on the coarse texels' screen grid:
    # dolly 41.17 / 37.87, +5.29; sweep 40.37 / 39.90, +7.62, so the median's bar went from 40.5 to 40.3. Along
    # the 97-frame paths the same change raised the sweep's median, 39.47 -> 39.55, and the dolly's least frame,
    # 35.38 -> 37.27: these six frames sample the pyramid's coarse phase, which moved.)
    set(LF_EVAL_WINDOW_TODAY
        --require psnr_seen_median>=40.3 --require psnr_seen_min>=37.5 --require gain_over_blend_seen_db>=5.0)
    set(LF_EVAL_WINDOW_GOAL
        --require psnr_seen_median>=35 --require psnr_seen_min>=31 --require gain_over_blend_seen_db>=3)
    add_test(NAME lf_scene_eval_window
             COMMAND lightfield-scene-eval ${LF_CONTENT_DIR}/scenes/window_eval.gltf --path dolly --path sweep
                     ${LF_EVAL_ARGS} --json ${CMAKE_BINARY_DIR}/scene-eval-window.json ${LF_EVAL_WINDOW_TODAY}
                     ${LF_EVAL_WINDOW_GOAL})
    # Must-show 3: the box along the +-60 degree orbit, over the pixels some grid view saw, at the orbit's own
    # 24 fps (97 frames, every 1.25 degrees: the six frames of 1.25 fps missed a dip at +45..+55 degrees).
    # (With the views' level of detail, the wide-baseline scan outside the grid, the renderer's focus defaults,
    # issue 12's level spacing, footprint rays and, session 8, each ray's focus chosen by the views' own depth
    # (the capture's, in the folder); session 9, where the corner views confirm nothing the views that see the
    # point choose, and the box's exit test is exact; session 10, the truth at 8 x 8 samples a pixel, where it
    # has converged (the 2 x 2 truth was itself 0.5-3.5 % off from it), the box's placement at 16 footprint rays
    # a pixel, and outside the grid the views that see the point choose first: 38.38 / 29.33 dB, 0.59 % off
    # (before that rule 36.03 / 24.52 dB, 1.03 %; the six frames at 1.25 fps 42.81 / 32.86 dB, 0.37 %, against
    # session 9's 2 x 2 truth 32.15 / 29.17 dB, 2.02 %). Every goal is met, so the test asserts them too;
    # docs/benchmarks.md "Issue 11, session 10".)
    set(LF_EVAL_BOX_TODAY
        --require psnr_seen_median>=38.0 --require psnr_seen_min>=29.0 --require seen_off_fraction<=0.0065)
    set(LF_EVAL_BOX_GOAL
        --require psnr_seen_median>=30 --require psnr_seen_min>=26 --require seen_off_fraction<=0.01)
    add_test(NAME lf_scene_eval_box
             COMMAND lightfield-scene-eval ${LF_CONTENT_DIR}/scenes/box_eval.gltf --path orbit --size 128x128
                     --fps 24 --plots ${LF_EVAL_OUT} --json ${CMAKE_BINARY_DIR}/scene-eval-box.json
                     ${LF_EVAL_BOX_TODAY} ${LF_EVAL_BOX_GOAL})
    set_tests_properties(lf_scene_eval_window lf_scene_eval_box PROPERTIES TIMEOUT 300
                         LABELS "scene;end-to-end" ENVIRONMENT "LF_DEVICE=cpu")
    # Must-show 6 as users meet it: an out-of-range path file is one error line naming the file and the field,
    # given before any GPU work.
    add_test(NAME lf_scene_eval_bad_path
             COMMAND lightfield-scene-eval ${LF_CONTENT_DIR}/scenes/window_eval.gltf
                     --path ${PROJECT_SOURCE_DIR}/Tests/Data/camera-paths/fps_out_of_range.json)
    set_tests_properties(lf_scene_eval_bad_path PROPERTIES TIMEOUT 60 LABELS "scene" ENVIRONMENT "LF_DEVICE=cpu"
        PASS_REGULAR_EXPRESSION "lightfield-scene-eval: error: [^\n]*fps_out_of_range.json: fps: expected a number in \\(0, 1000\\), got 2000")
endif()
