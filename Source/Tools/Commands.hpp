#pragma once
// The lightfield subcommands. Each takes the arguments after its name, returns the exit status, and
// throws UsageError (status 2) or lf::Error / std::exception (status 1) for main() to print.
#include <span>
#include <string>

namespace lf::tools {

int runRender(std::span<const std::string> arguments);
int runEval(std::span<const std::string> arguments);
int runSynth(std::span<const std::string> arguments);
int runInfo(std::span<const std::string> arguments);
int runCompare(std::span<const std::string> arguments);
int runCapture(std::span<const std::string> arguments);
int runCook(std::span<const std::string> arguments);
int runExtract(std::span<const std::string> arguments);
// `bench <benchmark>`: dispatches to the benchmark sub-commands (BenchCommand.cpp).
int runBench(std::span<const std::string> arguments);
int runBenchDecode(std::span<const std::string> arguments);
int runNodeBench(std::span<const std::string> arguments);
int runNodeRender(std::span<const std::string> arguments);
int runBenchFocus(std::span<const std::string> arguments);

} // namespace lf::tools
