# cmake -DBUILD_DIR=... -DSOURCE_DIR=<consumer> -DWORK_DIR=... [-DGENERATOR=Ninja] -P InstallConsumerTest.cmake
# Installs the build into WORK_DIR/prefix, then configures, builds (which cooks an asset with
# lightfield_cook() and the installed tool) and runs the consumer project against that prefix alone: its
# search path holds the prefix and nothing of the build tree or the source tree (no package registry, and
# no installed CMake file names either tree). Fails with the failing step's output.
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
file(GLOB_RECURSE configs ${prefix}/*/LightFieldConfig.cmake ${prefix}/*/LightFieldConfigVersion.cmake
     ${prefix}/*/LightFieldCook.cmake)
list(LENGTH configs configCount)
if(NOT configCount EQUAL 3)
    message(FATAL_ERROR "install should hold LightFieldConfig.cmake, its version file and LightFieldCook.cmake, "
                        "found: ${configs}")
endif()
foreach(file include/lightfield/Render/Renderer.hpp include/lightfield/Core/Grid.hpp
             include/lightfield/Cook/Cooker.hpp include/lightfield/Codec/ViewDecoder.hpp
             include/lightfield/Node/LfaAssetSource.hpp include/lightfield/lightfield.h bin/lightfield)
    if(NOT EXISTS ${prefix}/${file})
        message(FATAL_ERROR "install is missing ${file}")
    endif()
endforeach()
# The package must stand on its own: no installed CMake file may point back into the trees it came from.
get_filename_component(source_root ${SOURCE_DIR}/../../.. ABSOLUTE)
file(GLOB_RECURSE package_files ${prefix}/*.cmake)
foreach(file ${package_files})
    file(READ ${file} text)
    foreach(tree ${BUILD_DIR} ${source_root})
        string(FIND "${text}" "${tree}" found)
        if(NOT found EQUAL -1)
            message(FATAL_ERROR "${file} names ${tree}: the installed package is not relocatable")
        endif()
    endforeach()
endforeach()
run_step("installed tool" ${prefix}/bin/lightfield --help)
run_step("configure consumer" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
         -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
         -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
string(FIND "${last_output}" "lightfield_cook() cooks with ${prefix}/bin/lightfield" found)
if(found EQUAL -1)
    message(FATAL_ERROR "lightfield_cook() should use the installed tool ${prefix}/bin/lightfield:\n${last_output}")
endif()
run_step("build consumer (cooks with lightfield_cook)" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
if(NOT EXISTS ${WORK_DIR}/build/layered.lfa)
    message(FATAL_ERROR "the consumer's build did not cook layered.lfa")
endif()
run_step("run the C++ consumer" ${WORK_DIR}/build/consumer ${WORK_DIR}/build/layered.lfa)
message(STATUS "${last_output}")
run_step("run the C consumer" ${WORK_DIR}/build/consumer_c ${WORK_DIR}/build/layered.lfa)
message(STATUS "${last_output}")
