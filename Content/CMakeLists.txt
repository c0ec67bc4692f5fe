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
# Re-cooked only when the folder, the tool or these settings change.
include(${PROJECT_SOURCE_DIR}/cmake/LightFieldCook.cmake)
lightfield_cook(TARGET lf_content_layered_lfa ALL
                INPUT ${LF_CONTENT_DIR}/layered OUTPUT ${LF_CONTENT_DIR}/layered.lfa
                CODEC vp9 SCHEME single-i FOCUS_MAPS FOCUS_MAP_SCALE 1/4
                DEPENDS ${LF_CONTENT_DIR}/layered/lightfield.json)
install(FILES ${LF_CONTENT_DIR}/layered.lfa DESTINATION ${CMAKE_INSTALL_DATADIR}/lightfield/Content)
