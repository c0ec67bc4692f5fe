# Tools: the `lightfield` command line (docs/cli.md). Depends on every module below it.
#
# lf_tools_cli holds everything but main(), so the unit tests can read the commands' declarations directly.
add_library(lf_tools_cli STATIC
    Commands.hpp Commands.cpp
    RendererBackend.hpp RendererBackend.cpp
    CommonOptions.hpp CommonOptions.cpp
    CodecOptions.hpp CodecOptions.cpp
    ReportFields.hpp ReportFields.cpp
    EvaluationReport.hpp EvaluationReport.cpp
    RenderCommand.cpp
    EvalCommand.cpp
    SynthCommand.cpp
    InfoCommand.cpp
    GridReport.hpp GridReport.cpp
    CompareCommand.cpp
    CaptureCommand.cpp
    CookCommand.cpp
    ExtractCommand.cpp
    LfaInfo.hpp LfaInfo.cpp
    LfaPlayback.hpp LfaPlayback.cpp
    BenchFocusCommand.cpp
    BenchDecode.hpp BenchDecode.cpp
    BenchDecodeReport.hpp BenchDecodeReport.cpp
    BenchDecodeCommand.cpp
    NodeOptions.hpp NodeOptions.cpp
    NodeRenderCommand.cpp
    NodeBenchCommand.cpp
    ParetoFront.hpp ParetoFront.cpp
    BenchConfig.hpp BenchConfig.cpp
    BenchFocus.hpp BenchFocus.cpp
    BenchMaps.hpp BenchMaps.cpp BenchMapsCommand.cpp
    BenchReport.hpp BenchReport.cpp
    DisplayOptions.hpp DisplayOptions.cpp
    QuiltCommand.cpp
    LenticularCommand.cpp
)
target_link_libraries(lf_tools_cli PUBLIC lf_command_line lf_render lf_asset lf_scene lf_codec lf_cook lf_view_cache lf_runner lf_node_lfa lf_display
                                    PRIVATE lf_video_file nlohmann_json::nlohmann_json)
# The GPU backend is compiled in when lf_render holds the GpuRenderer (it links the Vulkan module then);
# a build without it still works, and `--backend gpu` reports that this build has no GPU renderer.
get_target_property(lf_render_sources lf_render SOURCES)
list(FILTER lf_render_sources INCLUDE REGEX "(^|/)GpuRenderer\\.cpp$")
if(TARGET lf_gpu AND lf_render_sources)
    target_link_libraries(lf_tools_cli PUBLIC lf_gpu)
    target_compile_definitions(lf_tools_cli PRIVATE LF_TOOLS_GPU_BACKEND=1)
else()
    target_compile_definitions(lf_tools_cli PRIVATE LF_TOOLS_GPU_BACKEND=0)
endif()
lf_set_warnings(lf_tools_cli)

add_executable(lightfield Main.cpp)
# The name the installed package gives the tool (an imported executable there), so lightfield_cook() and
# other projects name it the same way in-tree and installed.
add_executable(LightField::lightfield ALIAS lightfield)
target_link_libraries(lightfield PRIVATE lf_tools_cli)
target_compile_definitions(lightfield PRIVATE LF_VERSION="${PROJECT_VERSION}")
lf_set_warnings(lightfield)
