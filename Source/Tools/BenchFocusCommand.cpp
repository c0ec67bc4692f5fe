// lightfield bench focus: focus-map configurations compared on quality and GPU time (docs/benchmarks.md).
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/ProgressBar.hpp"
#include "Tools/BenchConfig.hpp"
#include "Tools/BenchFocus.hpp"
#include "Tools/BenchReport.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <set>

namespace lf::tools {

namespace {

constexpr std::array kCostMeasureNames{std::pair{CostMeasure::Auto, std::string_view("auto")},
                                       std::pair{CostMeasure::GpuTime, std::string_view("gpu")},
                                       std::pair{CostMeasure::CpuTime, std::string_view("cpu")}};

struct BenchFocusArguments {
    BenchPlan plan;
    std::vector<int> strides{4};
    std::vector<std::string> configs;
    bool listConfigs = false;
    std::optional<std::string> json;
    std::optional<std::string> csv;
    std::optional<std::string> png;
};

Command declare(BenchFocusArguments& a) {
    Command command(
        "lightfield bench focus", "focus-map configurations: quality vs GPU time, Pareto front",
        "Renders every configuration on every dataset and stride with the stride-K protocol and\n"
        "reports mean PSNR/SSIM, the median GPU time per render (timestamp queries), the ratios to\n"
        "the baseline (brute force, 32 hypotheses, variance; or --baseline NAME) of the same run and\n"
        "the Pareto front;\n"
        "also times synthesis from a given focus map against a single-texture copy. SPEC is\n"
        "[NAME:]key=value,... over the defaults (keys in docs/cli.md); without --config a built-in\n"
        "set runs. The brute-force baseline is added when no configuration is named 'baseline' and\n"
        "--baseline names no other.");
    command.arguments("DATASET", a.plan.datasets, "light field folders or .lfa assets")
        .integerList("stride", "K", a.strides, {2, 64}, "input spacing; a comma list or repeated")
        .values(
            "config", "SPEC", a.configs, [](const std::string& text) { return text; }, "a configuration")
        .defaultText("the built-in set")
        .flag("list-configs", a.listConfigs, "print the built-in configurations and exit")
        .text("baseline", "NAME", a.plan.baseline,
              "the configuration the ratios are against; the brute-force baseline is added only "
              "for the name 'baseline' when no configuration has it")
        .integer("repeats", "N", a.plan.repeats, {1, 100}, "renders of each target per configuration")
        .number("time-limit", "S", a.plan.secondsPerGroup, {0.0, 86400.0},
                "per dataset and stride, start no further repeat after S seconds (0: none)")
        .choice("front-cost", a.plan.frontCost, cli::NameTable<CostMeasure>(kCostMeasureNames),
                "what the Pareto front weighs PSNR against: auto = the process' CPU time on a CPU device "
                "(lavapipe runs in this process; other processes barely move it), GPU time elsewhere")
        .outputFile("json", a.json, "write the rows as a JSON array")
        .outputFile("csv", a.csv, "write the rows as CSV")
        .outputFile("png", a.png, "write the PSNR vs GPU time scatter with the Pareto front");
    addDeviceOption(command, a.plan.device);
    return command;
}

std::vector<BenchConfig> readConfigs(std::vector<std::string> specs, const std::string& baseline) {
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
    if (baseline == kBaselineName && !names.count(kBaselineName)) {
        configs.insert(configs.begin(), parseBenchConfig(std::string(kBaselineName) + ":" + baselineSpec()));
    } else if (!names.count(baseline)) {
        throw UsageError("--baseline " + baseline + ": no configuration has that name");
    }
    return configs;
}

int run(const BenchFocusArguments& a) {
    if (a.listConfigs) {
        for (const std::string& spec : builtInBenchConfigs()) {
            std::printf("%s\n", spec.c_str());
        }
        return 0;
    }
    if (a.plan.datasets.empty()) {
        throw UsageError("'lightfield bench focus' needs DATASET (see 'lightfield bench focus --help')");
    }
    BenchPlan plan = a.plan;
    plan.strides = a.strides;
    plan.configs = readConfigs(a.configs, plan.baseline);

    BenchOutcome outcome;
    {
        ProgressBar bar("benchmarking");
        outcome = runFocusBenchmark(plan, bar.callback());
    }
    std::fputs(benchTable(outcome).c_str(), stdout);
    if (a.json) {
        writeTextFileAtomically(*a.json, benchJson(outcome));
    }
    if (a.csv) {
        writeTextFileAtomically(*a.csv, benchCsv(outcome));
    }
    if (a.png) {
        writePng(*a.png, benchPlot(outcome));
    }
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> benchFocusCommand() {
    return std::make_unique<cli::DeclaredCommand<BenchFocusArguments>>(declare, run);
}

} // namespace lf::tools
