# Bundled demo content, generated at build time by the tool itself (`lightfield synth`), so the
# repository holds no binary images and the content always matches the current writer and format.
set(LF_CONTENT_DIR ${CMAKE_BINARY_DIR}/Content CACHE INTERNAL "Generated demo content")

# lf_add_synthetic_content(NAME name ARGS synth-arguments...): ${LF_CONTENT_DIR}/<name>, rebuilt when the
# tool changes. The sidecar is written last by writeLightFieldFolder, so it is the output to depend on.
function(lf_add_synthetic_content)
    cmake_parse_arguments(ARG "" "NAME" "ARGS" ${ARGN})
    set(folder ${LF_CONTENT_DIR}/${ARG_NAME})
    add_custom_command(
        OUTPUT ${folder}/lightfield.json
        COMMAND $<TARGET_FILE:lightfield> synth ${folder} ${ARG_ARGS}
        DEPENDS lightfield
        COMMENT "Generating light field content ${ARG_NAME}"
        VERBATIM)
    set_property(GLOBAL APPEND PROPERTY LF_CONTENT_OUTPUTS ${folder}/lightfield.json)
    install(DIRECTORY ${folder} DESTINATION ${CMAKE_INSTALL_DATADIR}/lightfield/Content)
endfunction()

# 5 x 5 views of 256 x 256: a background at d = -1 and two overlapping rectangles at d = 0.5 and 1.5,
# enough occlusion for a per-pixel focus to matter (about 6 MiB decoded).
lf_add_synthetic_content(NAME layered ARGS --scene layered --grid 5x5 --size 256x256)

get_property(outputs GLOBAL PROPERTY LF_CONTENT_OUTPUTS)
add_custom_target(lf_content ALL DEPENDS ${outputs})

# The same content cooked into an .lfa at build time (cmake/LightFieldCook.cmake): VP9, single-I, with the
# 16 cells' focus maps at 1/4 resolution for the precomputed focus mode; about 38 KB, 3-4 s to cook.
# Re-cooked only when the folder, the tool or these settings change. At the fixed CRF 26 / 4:4:4 8-bit, not
# the default --quality auto: the search renders its sample a dozen times on the CPU (about a minute here,
# docs/benchmarks.md "Cook quality"), which every build and CI run would pay for the tests' own asset.
include(${PROJECT_SOURCE_DIR}/cmake/LightFieldCook.cmake)
lightfield_cook(TARGET lf_content_layered_lfa ALL
                INPUT ${LF_CONTENT_DIR}/layered OUTPUT ${LF_CONTENT_DIR}/layered.lfa
                CODEC vp9 SCHEME single-i FOCUS_MAPS FOCUS_MAP_SCALE 1/4 OPTIONS --quality fixed
                DEPENDS ${LF_CONTENT_DIR}/layered/lightfield.json)
install(FILES ${LF_CONTENT_DIR}/layered.lfa DESTINATION ${CMAKE_INSTALL_DATADIR}/lightfield/Content)

# The project's glTF scenes (issue 6), written by lf-scene-content, and the light field the build captures
# from scene (a) and the still life with `lightfield capture` (thesis §3.7 grid). The capture parameters are passed to the
# generator too, so the gallery's window is exactly as large as the captured grid.
add_subdirectory(Generator)
set(LF_SCENE_DIR ${LF_CONTENT_DIR}/scenes)
set(LF_CAPTURE_GRID 7)
set(LF_CAPTURE_SIZE 256)
set(LF_CAPTURE_DISTANCE 8)
set(LF_CAPTURE_OVERLAP 0.995)
set(LF_CAPTURE_YFOV 0.7) # the capture camera's yfov in depth_study.glb
set(LF_CAPTURE_DIR ${LF_SCENE_DIR}/depth_study_capture)
# The display box's asset: still_life.glb from 1.3 m with a wider baseline (overlap 0.9), its box 1.8 m deep.
set(LF_BOX_DISTANCE 1.3)
set(LF_BOX_OVERLAP 0.9)
set(LF_BOX_DEPTH 1.8)
set(LF_BOX_CAPTURE_DIR ${LF_SCENE_DIR}/still_life_capture)
add_custom_command(
    OUTPUT ${LF_SCENE_DIR}/depth_study.glb ${LF_SCENE_DIR}/still_life.glb ${LF_SCENE_DIR}/gallery.gltf
           ${LF_SCENE_DIR}/window_eval.gltf ${LF_SCENE_DIR}/box_eval.gltf
    COMMAND $<TARGET_FILE:lf-scene-content> ${LF_SCENE_DIR}
            --capture-grid ${LF_CAPTURE_GRID} --capture-size ${LF_CAPTURE_SIZE}
            --capture-distance ${LF_CAPTURE_DISTANCE} --capture-overlap ${LF_CAPTURE_OVERLAP}
            --yfov ${LF_CAPTURE_YFOV}
            --window-asset depth_study.lfa --box-asset still_life_capture/lightfield
            --box-distance ${LF_BOX_DISTANCE} --box-overlap ${LF_BOX_OVERLAP} --box-depth ${LF_BOX_DEPTH}
            --window-capture depth_study_capture --box-capture still_life_capture
    DEPENDS lf-scene-content
    COMMENT "Generating the glTF scenes depth_study.glb, still_life.glb, gallery.gltf and the evaluation scenes"
    VERBATIM)
# Ground truth for the end-to-end check (docs/capture.md): three off-grid positions on the plane and three
# poses off it (X,Y,Z metres in the grid frame, +Z towards the viewer; yaw, pitch degrees). The off-plane
# poses stay behind the window (z > 0) and see the scene through the grid's 0.175 m extent.
add_custom_command(
    OUTPUT ${LF_CAPTURE_DIR}/capture.json
    COMMAND $<TARGET_FILE:lightfield> capture ${LF_SCENE_DIR}/depth_study.glb --out ${LF_CAPTURE_DIR}
            --grid ${LF_CAPTURE_GRID}x${LF_CAPTURE_GRID} --size ${LF_CAPTURE_SIZE}x${LF_CAPTURE_SIZE}
            --distance ${LF_CAPTURE_DISTANCE} --overlap ${LF_CAPTURE_OVERLAP} --supersample 3
            --on-plane 2.5,3.5 --on-plane 1.25,4.75 --on-plane 4.6,1.3
            --off-plane 0,0,0.2 --off-plane 0.01,-0.01,0.15,1.5,0 --off-plane -0.012,0.01,0.1,-1,0.5
    DEPENDS lightfield ${LF_SCENE_DIR}/depth_study.glb
    COMMENT "Capturing depth_study.glb as a ${LF_CAPTURE_GRID}x${LF_CAPTURE_GRID} light field"
    VERBATIM)
add_custom_command(
    OUTPUT ${LF_BOX_CAPTURE_DIR}/capture.json
    COMMAND $<TARGET_FILE:lightfield> capture ${LF_SCENE_DIR}/still_life.glb --out ${LF_BOX_CAPTURE_DIR}
            --grid ${LF_CAPTURE_GRID}x${LF_CAPTURE_GRID} --size ${LF_CAPTURE_SIZE}x${LF_CAPTURE_SIZE}
            --distance ${LF_BOX_DISTANCE} --overlap ${LF_BOX_OVERLAP}
    DEPENDS lightfield ${LF_SCENE_DIR}/still_life.glb
    COMMENT "Capturing still_life.glb as a ${LF_CAPTURE_GRID}x${LF_CAPTURE_GRID} light field"
    VERBATIM)
add_custom_target(lf_scene_content ALL
    DEPENDS ${LF_SCENE_DIR}/gallery.gltf ${LF_CAPTURE_DIR}/capture.json ${LF_BOX_CAPTURE_DIR}/capture.json)
# The example of cooking in a build pipeline: the captured depth_study light field becomes the .lfa the
# gallery's window shows (VP9, single I-frame, CRF 20, 4:4:4: 142 KiB; the cook's default CRF 26 / 4:4:4 would lose 0.07 dB more in rendered views, docs/benchmarks.md "Cook quality"). The display box shows the still life's folder directly.
lightfield_cook(TARGET lf_content_depth_study_lfa ALL
                INPUT ${LF_CAPTURE_DIR}/lightfield OUTPUT ${LF_SCENE_DIR}/depth_study.lfa
                CODEC vp9 SCHEME single-i CRF 20 OPTIONS --chroma 444 --no-view-depth
                DEPENDS ${LF_CAPTURE_DIR}/capture.json)
# (--no-view-depth: the capture's folder carries per-view depth, which a cook stores by default, .lfa 1.2. On
# this window the node's per-view-disparity focus measured lower, 0.1-0.9 dB a frame on the dolly and the sweep
# (docs/benchmarks.md "Per-view disparity on the window"), where on the display box it gains 1.7 dB median and
# 3.8 dB minimum; so the window ships without it and keeps its 1.1 bytes.)
install(FILES ${LF_SCENE_DIR}/depth_study.lfa ${LF_SCENE_DIR}/depth_study.glb ${LF_SCENE_DIR}/still_life.glb
        DESTINATION ${CMAKE_INSTALL_DATADIR}/lightfield/Content/scenes)
