# cmake -DTOOL=<lightfield> -DMODULE=<LightFieldCook.cmake> -DPROJECT_DIR=<CookProject> -DWORK_DIR=...
#       [-DGENERATOR=Ninja] -P CookShardsFunctionTest.cmake
# lightfield_cook(... SHARDS 4) on a 16 x 16 grid: the first build cooks four shards and merges them into
# the bytes of an unsharded cook; a second build does nothing; a changed view re-cooks only the shard that
# read it (and the merge); a changed reference view, which every shard reads, re-cooks all four.
include(${CMAKE_CURRENT_LIST_DIR}/CookTestSteps.cmake)

# build(what shards merged): builds, then checks which shards were cooked (a list of K, or none) and
# whether the merge ran.
function(build what shards merged)
    run_step("${what}" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
    set(cooked "")
    foreach(index 1 2 3 4)
        string(FIND "${last_output}" "Cooking shard ${index}/4 " found)
        if(NOT found EQUAL -1)
            list(APPEND cooked ${index})
        endif()
    endforeach()
    string(FIND "${last_output}" "Merging 4 shards" found)
    if(found EQUAL -1)
        set(didMerge FALSE)
    else()
        set(didMerge TRUE)
    endif()
    if(NOT "${cooked}" STREQUAL "${shards}" OR NOT didMerge STREQUAL merged)
        message(FATAL_ERROR "${what}: expected shards [${shards}] and merge=${merged}, got [${cooked}] and "
                            "merge=${didMerge}:\n${last_output}")
    endif()
    message(STATUS "${what}: shards [${cooked}], merge=${didMerge} as expected")
endfunction()

function(require_unsharded_bytes what)
    file(READ ${WORK_DIR}/build/asset.lfa merged HEX)
    run_step("unsharded cook" ${TOOL} cook ${WORK_DIR}/views ${WORK_DIR}/whole.lfa --crf 30)
    file(READ ${WORK_DIR}/whole.lfa whole HEX)
    if(NOT merged STREQUAL whole)
        message(FATAL_ERROR "${what}: the merged asset differs from an unsharded cook")
    endif()
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
run_step("synth" ${TOOL} synth ${WORK_DIR}/views --scene layered --grid 16x16 --size 32x32)
run_step("configure" ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
         -DLIGHTFIELD_EXECUTABLE=${TOOL} -DLIGHTFIELD_COOK_MODULE=${MODULE} -DINPUT=${WORK_DIR}/views -DCRF=30
         -DSHARDS=4)
build("first build" "1;2;3;4" TRUE)
require_unsharded_bytes("first build")
build("second build, nothing changed" "" FALSE)
# View (6, 4) is view 70: the 71st of the 255 views besides the reference (8, 8), in shard 2's run 63..126.
file(TOUCH ${WORK_DIR}/views/4_6.png)
build("view 6,4 touched" "2" TRUE)
require_unsharded_bytes("after one shard was cooked again")
file(TOUCH ${WORK_DIR}/views/8_8.png)
build("the reference view touched" "1;2;3;4" TRUE)
