# Plugin: the engine-facing layer (DESIGN §3, §5). Depends on Render, Asset and Gpu; Samples and Tools use it.
#   lf_node_shaders  the node's passes (GLSL -> SPIR-V at build time), sharing Shaders/include with Render
#   lf_node          the render-graph node (C++): assets, proxy instances, reflect/compile/execute
#   lf_runner        the hostless runner: its own device and targets, driving the same node
lf_add_shader_library(TARGET lf_node_shaders
    SOURCES Node/FocusPass/node_focus.comp
            Node/CompositePass/node_composite_vs.vert Node/CompositePass/node_composite_fs.frag
    # The temporal prior's focus dispatch and assets with the views' level chain (macros: see node_focus.comp);
    # the composite's variants for the level chain, the colour history and per-view disparity (node_composite_fs.frag).
    VARIANTS node_focus_prior=Node/FocusPass/node_focus.comp:LF_NODE_WITH_PRIOR
             node_focus_levels=Node/FocusPass/node_focus.comp:LF_NODE_WITH_LEVELS
             node_focus_prior_levels=Node/FocusPass/node_focus.comp:LF_NODE_WITH_PRIOR+LF_NODE_WITH_LEVELS
             node_composite_fs_levels=Node/CompositePass/node_composite_fs.frag:LF_NODE_WITH_LEVELS
             node_composite_fs_history=Node/CompositePass/node_composite_fs.frag:LF_NODE_WITH_HISTORY
             node_composite_fs_levels_history=Node/CompositePass/node_composite_fs.frag:LF_NODE_WITH_LEVELS+LF_NODE_WITH_HISTORY
             node_composite_fs_vd=Node/CompositePass/node_composite_fs.frag:LF_NODE_WITH_VIEW_DISPARITY
             node_composite_fs_levels_vd=Node/CompositePass/node_composite_fs.frag:LF_NODE_WITH_LEVELS+LF_NODE_WITH_VIEW_DISPARITY
             node_composite_fs_history_vd=Node/CompositePass/node_composite_fs.frag:LF_NODE_WITH_HISTORY+LF_NODE_WITH_VIEW_DISPARITY
             node_composite_fs_levels_history_vd=Node/CompositePass/node_composite_fs.frag:LF_NODE_WITH_LEVELS+LF_NODE_WITH_HISTORY+LF_NODE_WITH_VIEW_DISPARITY
             view_prepare_rgba8=${PROJECT_SOURCE_DIR}/Shaders/view_prepare.comp:LF_PREPARE_RGBA8
    INCLUDE_DIRS Node/shaders/include Node/FocusPass Node/CompositePass Node/ViewLevels Node/TemporalPrior Node/ColourHistory ${PROJECT_SOURCE_DIR}/Shaders/include)

add_library(lf_node STATIC
    Node/AssetSource.hpp Node/AssetSource.cpp
    Node/CellFocusMaps.hpp Node/CellFocusMaps.cpp
    Node/ViewDisparityMaps.hpp Node/ViewDisparityMaps.cpp
    Node/ViewDisparityTexture.hpp Node/ViewDisparityTexture.cpp
    Node/NodeAsset.hpp Node/NodeAsset.cpp
    Node/CameraMath.hpp Node/CameraMath.cpp
    Node/ViewResidency.hpp Node/ViewResidency.cpp
    Node/ViewLevels/ViewLevels.hpp Node/ViewLevels/ViewLevels.cpp
    Node/TemporalPrior/TemporalPrior.hpp Node/TemporalPrior/TemporalPrior.cpp
    Node/TemporalPrior/temporal_prior.h
    Node/ColourHistory/ColourHistory.hpp Node/ColourHistory/ColourHistory.cpp
    Node/ColourHistory/colour_history.h
    Node/ViewSelection.hpp Node/ViewSelection.cpp
    Node/NodeTypes.hpp Node/FetchCounts.cpp
    Node/DeferredDestruction.hpp Node/SampledArray.hpp
    Node/FocusPass/FocusPass.hpp Node/FocusPass/FocusPass.cpp Node/FocusPass/focus_params.h
    Node/FilterPass/FilterPass.hpp Node/FilterPass/FilterPass.cpp
    Node/CompositePass/CompositePass.hpp Node/CompositePass/CompositePass.cpp
    Node/CompositePass/composite_params.h
    Node/FrameArena.hpp Node/FrameArena.cpp
    Node/PassTimestamps.hpp Node/PassTimestamps.cpp
    Node/DrawPlan.hpp Node/DrawPlan.cpp
    Node/LightFieldNode.hpp Node/LightFieldNode.cpp
)
add_library(LightField::Node ALIAS lf_node)
target_include_directories(lf_node PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lightfield>)
target_link_libraries(lf_node PUBLIC lf_render lf_asset lf_gpu PRIVATE lf_node_shaders lf_shaders)
lf_set_warnings(lf_node)

add_library(lf_runner STATIC Runner/HostlessRunner.hpp Runner/HostlessRunner.cpp)
add_library(LightField::Runner ALIAS lf_runner)
target_link_libraries(lf_runner PUBLIC lf_node)
lf_set_warnings(lf_runner)

# The C ABI (include/lightfield/lightfield.h) as a shared library, liblightfield.so: only lf_* symbols are
# exported; the C++ core is linked in statically and hidden.
add_library(lf_c_api SHARED
    include/lightfield/lightfield.h
    CApi/Handles.hpp CApi/Guarded.inl CApi/Support.cpp CApi/NodeApi.cpp CApi/FocusApi.cpp CApi/TemporalApi.cpp CApi/AssetApi.cpp
    CApi/RunnerApi.cpp)
add_library(LightField::CApi ALIAS lf_c_api)
set_target_properties(lf_c_api PROPERTIES OUTPUT_NAME lightfield CXX_VISIBILITY_PRESET hidden
                                          VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(lf_c_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lf_c_api PUBLIC Vulkan::Headers PRIVATE lf_runner lf_asset)
lf_set_warnings(lf_c_api)
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    target_link_options(lf_c_api PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
endif()

# lf_node_lfa: cooked .lfa assets as node asset sources (views through the codec's view cache, the stored
# per-cell focus maps). A library of its own so lf_node (exported, installed) does not pull in FFmpeg.
if(TARGET lf_cook AND TARGET lf_view_cache)
    add_library(lf_node_lfa STATIC Node/LfaAssetSource.hpp Node/LfaAssetSource.cpp)
    target_link_libraries(lf_node_lfa PUBLIC lf_node lf_cook lf_view_cache)
    lf_set_warnings(lf_node_lfa)
    target_link_libraries(lf_c_api PRIVATE lf_node_lfa)
    target_compile_definitions(lf_c_api PRIVATE LF_CAPI_LFA=1)
endif()
