# Installation and the CMake package: `find_package(LightField)` then link LightField::CApi (the C ABI,
# liblightfield.so) or the C++ targets (Core, Asset, Lfa, Codec, CodecGpu, ViewCache, Cook, Gpu, Shaders,
# Render, Node, NodeLfa, Runner; static libraries), run LightField::lightfield (the tool, an imported
# executable) and call lightfield_cook() (cmake/LightFieldCook.cmake, included by the config). Public
# headers under include/lightfield/<Module>/. The lf_install_consumer test (Tests/Tools) installs into a
# temporary prefix and builds, cooks and renders with a small project that sees only that prefix.
include(CMakePackageConfigHelpers)

set(LF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/LightField)
set(LF_INSTALL_HEADERDIR ${CMAKE_INSTALL_INCLUDEDIR}/lightfield)

# The exported libraries and their names in the package. A module that is not (yet) a target is skipped,
# so the install works at every stage of the project.
set(lf_export_names lf_core Core lf_asset Asset lf_lfa Lfa lf_codec Codec lf_codec_gpu CodecGpu
                    lf_view_cache ViewCache lf_cook Cook lf_gpu Gpu lf_shaders Shaders lf_render Render
                    lf_node_shaders NodeShaders lf_node Node lf_node_lfa NodeLfa lf_runner Runner lf_c_api CApi
                    lightfield lightfield)
set(LF_INSTALLED_TARGETS "")
while(lf_export_names)
    list(POP_FRONT lf_export_names target name)
    if(TARGET ${target})
        set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
        list(APPEND LF_INSTALLED_TARGETS ${target})
    endif()
endwhile()

# lf_core carries the include/lightfield install include directory for every module. The shader library's
# headers are included as "lf_shared.h" (as GLSL includes them), so its folder is on the path too.
if(TARGET lf_shaders)
    target_include_directories(lf_shaders PUBLIC $<INSTALL_INTERFACE:${LF_INSTALL_HEADERDIR}/Shaders>)
    install(FILES ${PROJECT_BINARY_DIR}/Shaders/lf_shaders/Shaders.hpp DESTINATION ${LF_INSTALL_HEADERDIR}/lf_shaders)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/Shaders/include/ DESTINATION ${LF_INSTALL_HEADERDIR}/Shaders
            FILES_MATCHING PATTERN "*.h")
endif()

install(TARGETS ${LF_INSTALLED_TARGETS} EXPORT LightFieldTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Headers of the library modules (the CLI's are private to it).
foreach(module Core Asset Codec Gpu Render Cook)
    if(EXISTS ${PROJECT_SOURCE_DIR}/Source/${module})
        install(DIRECTORY ${PROJECT_SOURCE_DIR}/Source/${module}/ DESTINATION ${LF_INSTALL_HEADERDIR}/${module}
                FILES_MATCHING PATTERN "*.hpp"
                PATTERN "VideoFile*.hpp" EXCLUDE) # lf_video_file is not exported
    endif()
endforeach()

# The plugin layer: the node and runner headers beside the modules', the C ABI header at
# include/lightfield/lightfield.h.
foreach(folder Node Runner)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/Plugin/${folder}/ DESTINATION ${LF_INSTALL_HEADERDIR}/${folder}
            FILES_MATCHING PATTERN "*.hpp" PATTERN "shaders" EXCLUDE)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/Plugin/include/lightfield/lightfield.h DESTINATION ${LF_INSTALL_HEADERDIR})

install(EXPORT LightFieldTargets NAMESPACE LightField:: FILE LightFieldTargets.cmake
        DESTINATION ${LF_INSTALL_CMAKEDIR})

# What the config must find again for the exported link interfaces (static libraries also export their
# private dependencies, as $<LINK_ONLY:...>).
set(LF_CONFIG_NEEDS_VULKAN OFF)
if(TARGET lf_gpu)
    set(LF_CONFIG_NEEDS_VULKAN ON)
endif()
set(LF_CONFIG_NEEDS_FFMPEG OFF)
if(TARGET lf_codec)
    set(LF_CONFIG_NEEDS_FFMPEG ON)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LightFieldConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/LightFieldConfig.cmake
                              INSTALL_DESTINATION ${LF_INSTALL_CMAKEDIR})
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/LightFieldConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/LightFieldConfig.cmake ${PROJECT_BINARY_DIR}/LightFieldConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/LightFieldCook.cmake
        DESTINATION ${LF_INSTALL_CMAKEDIR})
