# cmake -DTOOL=<lightfield> -DMODULE=<LightFieldCook.cmake> -DPROJECT_DIR=<CookProject> -DWORK_DIR=...
#       [-DGENERATOR=Ninja] -P CookShardsFunctionTest.cmake
# lightfield_cook(... SHARDS 4) on a 16 x 16 grid, at a fixed CRF and at the default --quality auto: the first
# build chooses the quality once, cooks four shards and merges them into the bytes of an unsharded cook; a
# second build does nothing; a changed view re-cooks only the shard that read it (and the merge), without
# choosing again; a changed view of the quality search's sample chooses again and re-cooks every shard, as
# does a changed reference view, which every shard reads.
include(${CMAKE_CURRENT_LIST_DIR}/CookTestSteps.cmake)

# build(what dir shards merged chose): builds `dir`, then checks which shards were cooked (a list of K, or
# none), whether the merge ran and whether the quality was chosen.
function(build what dir shards merged chose)
    run_step("${what}" ${CMAKE_COMMAND} --build ${dir})
    set(cooked "")
    foreach(index 1 2 3 4)
        string(FIND "${last_output}" "Cooking shard ${index}/4 " found)
        if(NOT found EQUAL -1)
            list(APPEND cooked ${index})
        endif()
    endforeach()
    set(didMerge FALSE)
    string(FIND "${last_output}" "Merging 4 shards" found)
    if(NOT found EQUAL -1)
        set(didMerge TRUE)
    endif()
    set(didChoose FALSE)
    string(FIND "${last_output}" "Choosing the quality" found)
    if(NOT found EQUAL -1)
        set(didChoose TRUE)
    endif()
    if(NOT "${cooked}" STREQUAL "${shards}" OR NOT didMerge STREQUAL merged OR NOT didChoose STREQUAL chose)
        message(FATAL_ERROR "${what}: expected shards [${shards}], merge=${merged} and choice=${chose}, got "
                            "[${cooked}], merge=${didMerge} and choice=${didChoose}:\n${last_output}")
    endif()
    message(STATUS "${what}: shards [${cooked}], merge=${didMerge}, choice=${didChoose} as expected")
    set(last_output "${last_output}" PARENT_SCOPE)
endfunction()

# How many steps of the last build ran the quality search (each prints "choosing quality" in its time line).
function(require_searches what count)
    string(REGEX MATCHALL "choosing quality [0-9]" searches "${last_output}")
    list(LENGTH searches found)
    if(NOT found EQUAL count)
        message(FATAL_ERROR "${what}: ${found} steps searched for the quality, expected ${count}:\n${last_output}")
    endif()
endfunction()

# The merged asset of `dir` against `lightfield cook` of the same views with the same settings in one process.
function(require_unsharded_bytes what dir)
    run_step("unsharded cook" ${TOOL} cook ${WORK_DIR}/views ${WORK_DIR}/whole.lfa ${ARGN})
    file(READ ${dir}/asset.lfa merged HEX)
    file(READ ${WORK_DIR}/whole.lfa whole HEX)
    if(NOT merged STREQUAL whole)
        message(FATAL_ERROR "${what}: the merged asset differs from an unsharded cook")
    endif()
endfunction()

function(configure dir crf)
    run_step("configure ${dir}" ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${dir} -G ${GENERATOR}
             -DLIGHTFIELD_EXECUTABLE=${TOOL} -DLIGHTFIELD_COOK_MODULE=${MODULE} -DINPUT=${WORK_DIR}/views
             -DCRF=${crf} -DSHARDS=4)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
run_step("synth" ${TOOL} synth ${WORK_DIR}/views --scene layered --grid 16x16 --size 32x32)

# A fixed CRF: the choice step only records that there is nothing to choose.
set(fixed ${WORK_DIR}/build-fixed)
configure(${fixed} 30)
build("fixed: first build" ${fixed} "1;2;3;4" TRUE TRUE)
require_searches("fixed: first build" 0)
require_unsharded_bytes("fixed: first build" ${fixed} --crf 30)
build("fixed: second build, nothing changed" ${fixed} "" FALSE FALSE)
# View (6, 4) is view 70: the 71st of the 255 views besides the reference (8, 8), in shard 2's run 63..126.
file(TOUCH ${WORK_DIR}/views/4_6.png)
build("fixed: view 6,4 touched" ${fixed} "2" TRUE FALSE)
require_unsharded_bytes("fixed: after one shard was cooked again" ${fixed} --crf 30)
file(TOUCH ${WORK_DIR}/views/8_8.png)
build("fixed: the reference view touched" ${fixed} "1;2;3;4" TRUE FALSE)

# --quality auto (the default): chosen once, the shards read the choice.
set(auto ${WORK_DIR}/build-auto)
configure(${auto} "")
build("auto: first build" ${auto} "1;2;3;4" TRUE TRUE)
require_searches("auto: first build" 1) # the choice step's; the shards read it
require_unsharded_bytes("auto: first build" ${auto})
file(STRINGS ${auto}/asset.quality chosen REGEX "^chosen ")
if(NOT chosen MATCHES "^chosen crf=[0-9]+ ")
    message(FATAL_ERROR "auto: the choice file holds no chosen quality: '${chosen}'")
endif()
build("auto: second build, nothing changed" ${auto} "" FALSE FALSE)
# (2, 5) is outside the search's sample (its 9 x 9 window, columns and rows 4..12 about the reference), view
# 82 in shard 2's run: its shard alone.
file(TOUCH ${WORK_DIR}/views/5_2.png)
build("auto: view 2,5 touched" ${auto} "2" TRUE FALSE)
# (9, 7) is in the sample: the quality is chosen again and, the choice being an input of every shard, all
# four are cooked again.
file(TOUCH ${WORK_DIR}/views/7_9.png)
build("auto: sample view 9,7 touched" ${auto} "1;2;3;4" TRUE TRUE)
require_searches("auto: sample view 9,7 touched" 1)
require_unsharded_bytes("auto: after choosing again" ${auto})
