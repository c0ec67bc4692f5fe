// lightfield bench: benchmarks that print a table and write JSON/CSV (docs/benchmarks.md). Each
// sub-command is one line of kSubcommands.
#include "Tools/ArgumentParser.hpp"
#include "Tools/Commands.hpp"

#include <algorithm>
#include <cstdio>

namespace lf::tools {

namespace {

struct Subcommand {
    const char* name;
    const char* summary;
    int (*run)(std::span<const std::string> arguments);
};

constexpr Subcommand kSubcommands[] = {
    {"decode", "video schemes: random-view decode time, size, decoded and rendered PSNR", runBenchDecode},
    {"node", "render node: live/precomputed/hybrid GPU time, fetches per pixel, memory", runNodeBench},
};

std::string subcommandList() {
    std::string out;
    for (const Subcommand& s : kSubcommands) {
        out += std::string("  ") + s.name +
               std::string(14 - std::min<std::size_t>(13, std::string(s.name).size()), ' ') + s.summary +
               "\n";
    }
    return out;
}

} // namespace

int runBench(std::span<const std::string> arguments) {
    if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h") {
        std::FILE* stream = arguments.empty() ? stderr : stdout;
        std::fputs(
            ("usage: lightfield bench <benchmark> [options]\n\nbenchmarks:\n" + subcommandList()).c_str(),
            stream);
        return arguments.empty() ? 2 : 0;
    }
    for (const Subcommand& s : kSubcommands) {
        if (arguments[0] == s.name) {
            return s.run(arguments.subspan(1));
        }
    }
    std::string names;
    for (const Subcommand& s : kSubcommands) {
        names += (names.empty() ? "" : ", ") + std::string(s.name);
    }
    throw UsageError("unknown benchmark '" + arguments[0] + "' (benchmarks: " + names + ")");
}

} // namespace lf::tools
