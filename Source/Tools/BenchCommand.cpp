// lightfield bench: benchmarks that print a table and write JSON/CSV (docs/benchmarks.md). Each
// sub-command is one line of kSubcommands.
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/ArgumentParser.hpp"
#include "Tools/BenchReport.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ProgressBar.hpp"
#include "Tools/ValueParsing.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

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
    {"focus", "focus-map configurations: quality vs GPU time, Pareto front", runBenchFocus},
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

// "a,b" and repeated options alike.
std::vector<std::string> listValues(const ParsedArguments& parsed, const std::string& name) {
    std::vector<std::string> out;
    for (const std::string& value : parsed.values(name)) {
        std::size_t start = 0;
        while (start <= value.size()) {
            const std::size_t end = std::min(value.find(',', start), value.size());
            if (end > start) {
                out.push_back(value.substr(start, end - start));
            }
            start = end + 1;
        }
    }
    return out;
}

ArgumentParser benchFocusParser() {
    ArgumentParser parser(
        "lightfield bench focus", "--dataset PATH [--stride K] [--config SPEC]... [options]",
        "Renders every configuration on every dataset and stride with the stride-K protocol and\n"
        "reports mean PSNR/SSIM, the median GPU time per render (timestamp queries), the ratios to\n"
        "the baseline (brute force, 32 hypotheses, variance) of the same run and the Pareto front;\n"
        "also times synthesis from a given focus map against a single-texture copy. SPEC is\n"
        "[NAME:]key=value,... over the defaults (keys in docs/cli.md); without --config a built-in\n"
        "set runs. The baseline is added when no configuration is named 'baseline'.");
    parser.option("dataset", "PATH", "light field folder; repeatable or a comma list", true)
        .option("stride", "K", "input spacing, 2..64; repeatable or a comma list (default 4)", true)
        .option("config", "SPEC", "a configuration; repeatable (default: the built-in set)", true)
        .flag("list-configs", "print the built-in configurations and exit")
        .option("repeats", "N", "renders of each target per configuration, 1..100 (default 3)")
        .option("json", "FILE", "write the rows as a JSON array")
        .option("csv", "FILE", "write the rows as CSV")
        .option("png", "FILE", "write the PSNR vs GPU time scatter with the Pareto front")
        .option("device", "auto|gpu|cpu", "Vulkan device (default auto; LF_DEVICE overrides)");
    return parser;
}

std::vector<BenchConfig> readConfigs(const ParsedArguments& parsed) {
    std::vector<std::string> specs = parsed.values("config");
    if (specs.empty()) {
        specs = builtInBenchConfigs();
    }
    std::vector<BenchConfig> configs;
    std::set<std::string> names;
    for (const std::string& spec : specs) {
        configs.push_back(parseBenchConfig(spec));
        if (!names.insert(configs.back().name).second) {
            throw UsageError("two configurations are named '" + configs.back().name + "'");
        }
    }
    if (!names.count(kBaselineName)) {
        configs.insert(configs.begin(), parseBenchConfig(std::string(kBaselineName) + ":" + baselineSpec()));
    }
    return configs;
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

int runBenchFocus(std::span<const std::string> arguments) {
    const ArgumentParser parser = benchFocusParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    if (parsed.has("list-configs")) {
        for (const std::string& spec : builtInBenchConfigs()) {
            std::printf("%s\n", spec.c_str());
        }
        return 0;
    }
    BenchPlan plan;
    plan.datasets = listValues(parsed, "dataset");
    if (plan.datasets.empty()) {
        throw UsageError("'lightfield bench focus' needs --dataset PATH");
    }
    for (const std::string& text : listValues(parsed, "stride")) {
        plan.strides.push_back(parseInt("stride", text, 2, 64));
    }
    if (plan.strides.empty()) {
        plan.strides.push_back(4);
    }
    plan.configs = readConfigs(parsed);
    if (const auto text = parsed.value("repeats")) {
        plan.repeats = parseInt("repeats", *text, 1, 100);
    }
    if (const auto text = parsed.value("device")) {
        plan.device = DeviceChoice(parseChoice("device", *text, "auto|gpu|cpu"));
    }
    // A benchmark takes minutes: refuse unwritable destinations before it.
    const auto json = readOutputPath(parsed, "json");
    const auto csv = readOutputPath(parsed, "csv");
    const auto png = readOutputPath(parsed, "png");

    BenchOutcome outcome;
    {
        ProgressBar bar("benchmarking");
        outcome = runFocusBenchmark(plan, bar.callback());
    }
    std::fputs(benchTable(outcome).c_str(), stdout);
    if (json) {
        writeTextFile(*json, benchJson(outcome));
    }
    if (csv) {
        writeTextFile(*csv, benchCsv(outcome));
    }
    if (png) {
        writePng(*png, benchPlot(outcome));
    }
    return 0;
}

} // namespace lf::tools
