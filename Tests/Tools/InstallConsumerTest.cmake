# cmake -DBUILD_DIR=... -DSOURCE_DIR=<consumer> -DWORK_DIR=... [-DGENERATOR=Ninja] -P InstallConsumerTest.cmake
# Installs the build into WORK_DIR/prefix, then configures, builds and runs the consumer project against it
# with find_package(LightField). Fails with the failing step's output.
function(run_step what)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT status EQUAL 0)
        message(FATAL_ERROR "${what} failed (${status}):\n${out}\n${err}")
    endif()
    message(STATUS "${what}: ok")
    set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run_step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# CMAKE_INSTALL_LIBDIR may be lib or lib/<multiarch>: look for the config rather than assume.
file(GLOB_RECURSE configs ${prefix}/*/LightFieldConfig.cmake ${prefix}/*/LightFieldConfigVersion.cmake)
list(LENGTH configs configCount)
if(NOT configCount EQUAL 2)
    message(FATAL_ERROR "install should hold LightFieldConfig.cmake and its version file, found: ${configs}")
endif()
foreach(file include/lightfield/Render/Renderer.hpp include/lightfield/Core/Grid.hpp bin/lightfield)
    if(NOT EXISTS ${prefix}/${file})
        message(FATAL_ERROR "install is missing ${file}")
    endif()
endforeach()
run_step("installed tool" ${prefix}/bin/lightfield --help)
run_step("configure consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
         -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run_step("build consumer" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run_step("run consumer" ${WORK_DIR}/build/consumer)
message(STATUS "${last_output}")
