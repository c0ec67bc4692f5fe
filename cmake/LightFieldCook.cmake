# lightfield_cook(): cook a light field folder into an .lfa asset at build time (docs/cli.md).
#
#   lightfield_cook(TARGET name INPUT folder OUTPUT file.lfa
#                   [CODEC vp9|hevc] [SCHEME single-i|all-i|gop:N|one-gop] [CRF n] [REFERENCE C,R]
#                   [FOCUS_MAPS] [FOCUS_MAP_SCALE 1|1/2|1/4|1/8] [OPTIONS extra cook arguments...]
#                   [SHARDS n] [DEPENDS files or targets that produce the input...] [ALL])
#
# SHARDS n (single-I): one step `lightfield cook --choose-quality` that chooses the quality once (with the
# default --quality auto: the search on the grid's sample; with a fixed quality it only records that), then
# n build steps `lightfield cook --shard K/n --quality-from` that read that choice instead of each searching,
# each writing a partial cook beside the output and a dependency file listing exactly the views it read, then
# one `lightfield cook --merge` step. The build tool runs the shards in parallel, and after a view changes
# re-runs only the shard that read it (and the merge); a changed view of the quality search's sample (and the
# reference, in every shard) re-runs the choice and every shard. The merged file is byte-identical to an
# unsharded cook (docs/asset-format.md).
#
# Re-cooks only when an input changes: the view files and sidecar in INPUT (or, when INPUT is generated
# during the build, the DEPENDS that produce it), the cooking tool, and a stamp file
# holding the settings, which is rewritten only when the settings change. The tool is LightField::lightfield:
# the in-tree target, or the imported executable of an installed package (find_package(LightField)); without
# either, LIGHTFIELD_EXECUTABLE (found on PATH by default).
function(lightfield_cook)
    cmake_parse_arguments(ARG "FOCUS_MAPS;ALL" "TARGET;INPUT;OUTPUT;CODEC;SCHEME;CRF;REFERENCE;FOCUS_MAP_SCALE;SHARDS"
                          "OPTIONS;DEPENDS" ${ARGN})
    foreach(required TARGET INPUT OUTPUT)
        if(NOT ARG_${required})
            message(FATAL_ERROR "lightfield_cook: ${required} is required")
        endif()
    endforeach()
    if(TARGET LightField::lightfield)
        set(tool $<TARGET_FILE:LightField::lightfield>)
        get_target_property(imported LightField::lightfield IMPORTED)
        if(imported)
            set(tool_dependency $<TARGET_FILE:LightField::lightfield>) # re-cook when the installed tool changes
        else()
            get_target_property(tool_dependency LightField::lightfield ALIASED_TARGET)
        endif()
    else()
        if(NOT LIGHTFIELD_EXECUTABLE)
            find_program(LIGHTFIELD_EXECUTABLE lightfield REQUIRED)
        endif()
        set(tool ${LIGHTFIELD_EXECUTABLE})
        set(tool_dependency ${LIGHTFIELD_EXECUTABLE})
    endif()

    set(settings "")
    if(ARG_CODEC)
        list(APPEND settings --codec ${ARG_CODEC})
    endif()
    if(ARG_SCHEME)
        list(APPEND settings --scheme ${ARG_SCHEME})
    endif()
    if(ARG_CRF)
        list(APPEND settings --crf ${ARG_CRF})
    endif()
    if(ARG_REFERENCE)
        list(APPEND settings --reference ${ARG_REFERENCE})
    endif()
    if(ARG_FOCUS_MAPS)
        list(APPEND settings --focus-maps)
    endif()
    if(ARG_FOCUS_MAP_SCALE)
        list(APPEND settings --focus-map-scale ${ARG_FOCUS_MAP_SCALE})
    endif()
    list(APPEND settings ${ARG_OPTIONS})

    # The stamp changes (and so triggers a re-cook) only when the settings do: file(CONFIGURE) leaves an
    # unchanged file untouched.
    set(stamp ${CMAKE_CURRENT_BINARY_DIR}/lightfield_cook/${ARG_TARGET}.settings)
    string(REPLACE ";" " " settings_text "${settings}")
    file(CONFIGURE OUTPUT ${stamp} CONTENT "input=${ARG_INPUT}\nsettings=${settings_text}\nshards=${ARG_SHARDS}\n"
         @ONLY)

    # An INPUT that exists at configure time: its files, re-globbed at build time so added views count.
    # An INPUT the build generates: DEPENDS names what produces it (globbing it would re-run CMake).
    set(inputs "")
    if(NOT ARG_DEPENDS)
        file(GLOB inputs CONFIGURE_DEPENDS ${ARG_INPUT}/*.png ${ARG_INPUT}/*.jpg ${ARG_INPUT}/*.jpeg
             ${ARG_INPUT}/*.PNG ${ARG_INPUT}/*.JPG ${ARG_INPUT}/lightfield.json ${ARG_INPUT}/parameters.cfg)
    endif()
    get_filename_component(output_dir ${ARG_OUTPUT} DIRECTORY)
    if(ARG_SHARDS)
        if(NOT ARG_SHARDS MATCHES "^[1-9][0-9]*$")
            message(FATAL_ERROR "lightfield_cook: SHARDS must be a whole number of shards, got '${ARG_SHARDS}'")
        endif()
        # The choice depends on the sample views it read (its dependency file), the settings and the tool. Each
        # shard depends on the choice and on the views it read (the sample's too: it checks their hashes
        # against the choice's), the sidecar, the settings and the tool; not on the other shards' views.
        get_filename_component(name ${ARG_OUTPUT} NAME_WE)
        set(choice ${output_dir}/${name}.quality)
        add_custom_command(
            OUTPUT ${choice}
            COMMAND ${CMAKE_COMMAND} -E make_directory ${output_dir}
            COMMAND ${tool} cook ${ARG_INPUT} ${choice} --choose-quality --depfile ${choice}.d ${settings}
            DEPFILE ${choice}.d
            DEPENDS ${ARG_DEPENDS} ${stamp} ${tool_dependency}
            COMMENT "Choosing the quality of light field ${ARG_INPUT} for ${ARG_SHARDS} shards"
            VERBATIM)
        set(parts "")
        foreach(index RANGE 1 ${ARG_SHARDS})
            set(part ${output_dir}/${name}.shard-${index}-of-${ARG_SHARDS}.lfp)
            list(APPEND parts ${part})
            add_custom_command(
                OUTPUT ${part}
                COMMAND ${CMAKE_COMMAND} -E make_directory ${output_dir}
                COMMAND ${tool} cook ${ARG_INPUT} ${part} --shard ${index}/${ARG_SHARDS} --quality-from ${choice}
                        --depfile ${part}.d ${settings}
                DEPFILE ${part}.d
                DEPENDS ${choice} ${ARG_DEPENDS} ${stamp} ${tool_dependency}
                COMMENT "Cooking shard ${index}/${ARG_SHARDS} of light field ${ARG_INPUT}"
                VERBATIM)
        endforeach()
        add_custom_command(
            OUTPUT ${ARG_OUTPUT}
            COMMAND ${tool} cook --merge ${parts} ${ARG_OUTPUT}
            DEPENDS ${parts} ${tool_dependency}
            COMMENT "Merging ${ARG_SHARDS} shards of light field ${ARG_INPUT} -> ${ARG_OUTPUT}"
            VERBATIM)
    else()
        add_custom_command(
            OUTPUT ${ARG_OUTPUT}
            COMMAND ${CMAKE_COMMAND} -E make_directory ${output_dir}
            COMMAND ${tool} cook ${ARG_INPUT} ${ARG_OUTPUT} ${settings}
            DEPENDS ${inputs} ${ARG_DEPENDS} ${stamp} ${tool_dependency}
            COMMENT "Cooking light field ${ARG_INPUT} -> ${ARG_OUTPUT}"
            VERBATIM)
    endif()
    if(ARG_ALL)
        add_custom_target(${ARG_TARGET} ALL DEPENDS ${ARG_OUTPUT})
    else()
        add_custom_target(${ARG_TARGET} DEPENDS ${ARG_OUTPUT})
    endif()
endfunction()
