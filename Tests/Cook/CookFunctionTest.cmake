# cmake -DTOOL=<lightfield> -DMODULE=<LightFieldCook.cmake> -DPROJECT_DIR=<CookProject> -DWORK_DIR=...
#       [-DGENERATOR=Ninja] -P CookFunctionTest.cmake
# lightfield_cook() cooks at build time and re-cooks only when an input or a setting changes: builds a
# small project and checks, build after build, whether the asset was cooked again.
include(${CMAKE_CURRENT_LIST_DIR}/CookTestSteps.cmake)

# build(what expect): builds and checks that it cooked (expect TRUE) or did not (FALSE).
function(build what expect)
    run_step("${what}" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
    string(FIND "${last_output}" "Cooking light field" found)
    if(found EQUAL -1)
        set(cooked FALSE)
    else()
        set(cooked TRUE)
    endif()
    if(NOT cooked STREQUAL expect)
        message(FATAL_ERROR "${what}: expected cooked=${expect}, got ${cooked}:\n${last_output}")
    endif()
    message(STATUS "${what}: cooked=${cooked} as expected")
endfunction()

function(configure crf)
    run_step("configure CRF ${crf}" ${CMAKE_COMMAND} -S ${PROJECT_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
             -DLIGHTFIELD_EXECUTABLE=${TOOL} -DLIGHTFIELD_COOK_MODULE=${MODULE} -DINPUT=${WORK_DIR}/views -DCRF=${crf})
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
run_step("synth" ${TOOL} synth ${WORK_DIR}/views --scene plane --grid 2x2 --size 16x16)
configure(30)
build("first build" TRUE)
file(READ ${WORK_DIR}/build/asset.lfa first HEX)
build("second build, nothing changed" FALSE)
configure(30)
build("re-configured with the same settings" FALSE)
file(TOUCH ${WORK_DIR}/views/1_1.png)
build("a view touched" TRUE)
file(READ ${WORK_DIR}/build/asset.lfa again HEX)
if(NOT first STREQUAL again)
    message(FATAL_ERROR "re-cooking unchanged views gave different bytes")
endif()
configure(40)
build("CRF changed" TRUE)
file(READ ${WORK_DIR}/build/asset.lfa changed HEX)
if(first STREQUAL changed)
    message(FATAL_ERROR "a different CRF gave the same bytes")
endif()
