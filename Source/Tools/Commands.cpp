#include "Tools/Commands.hpp"

namespace lf::tools {

namespace {

constexpr const char* kEpilogue =
    "DATASET is a light field folder or an .lfa asset. 'lightfield --version' prints the\n"
    "version. Exit status: 0 success, 1 error, 2 bad usage.\n";

cli::CommandGroup makeCommands() {
    auto bench = std::make_unique<cli::CommandGroup>(
        "lightfield bench", "benchmarks: tables with JSON and CSV (docs/benchmarks.md)", "benchmark");
    bench->add(benchDecodeCommand()).add(benchNodeCommand()).add(benchFocusCommand()).add(benchMapsCommand());
    cli::CommandGroup tool("lightfield", "Light field rendering engine command line.", "command", kEpilogue);
    tool.add(renderCommand())
        .add(evalCommand())
        .add(synthCommand())
        .add(infoCommand())
        .add(compareCommand())
        .add(captureCommand())
        .add(cookCommand())
        .add(extractCommand())
        .add(std::move(bench))
        .add(nodeRenderCommand())
        .add(quiltCommand())
        .add(lenticularCommand());
    return tool;
}

} // namespace

const cli::CommandGroup& lightfieldCommands() {
    static const cli::CommandGroup commands = makeCommands();
    return commands;
}

} // namespace lf::tools
