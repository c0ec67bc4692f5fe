// lightfield bench focus: the configuration strings, the Pareto front, the plot, and one small run of the
// real tool on the build-time content writing JSON, CSV and PNG.
#include "CommandLine/Command.hpp"
#include "Core/ImageIO.hpp"
#include "Core/PlotScatter.hpp"
#include "Core/TestFiles.hpp"
#include "Tools/BenchConfig.hpp"
#include "Tools/BenchFocus.hpp"
#include "Tools/ParetoFront.hpp"
#include "Tools/ToolRunner.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace lf;
using namespace lf::tools;
using Catch::Matchers::Contains;
using lf::cli::UsageError;

TEST_CASE("a benchmark configuration spec sets the options it names", "[tools][bench]") {
    const BenchConfig c = parseBenchConfig(
        "best:scan=pyramid,dispersion=erange,colour=wyuv,views=16,block=single,hypotheses=24,edges=alternate,"
        "filters=median+kuwahara,saddle=0.5,border");
    CHECK(c.name == "best");
    CHECK(c.settings.scan == ScanMethod::Pyramid);
    CHECK(c.settings.dispersion == DispersionMetric::ElementRange);
    CHECK(c.settings.colourDistance == ColourDistance::WeightedYuv);
    CHECK(c.settings.dispersionViews == 16);
    CHECK(c.settings.block == BlockPattern::Single);
    CHECK(c.settings.hypotheses == 24);
    CHECK(c.settings.edges == EdgeSampling::Alternate);
    CHECK(c.settings.filters == std::vector<MapFilter>{MapFilter::Median, MapFilter::Kuwahara});
    CHECK(c.settings.saddleDetection);
    CHECK(c.settings.saddleSensitivity == 0.5f);
    CHECK(c.settings.borderDetection);

    CHECK(parseBenchConfig("filters=none").settings.filters.empty());
    // A later key replaces an earlier one, so the built-in set extends the baseline's spec.
    CHECK(parseBenchConfig("hypotheses=8,views=16,hypotheses=12").settings.hypotheses == 12);
    CHECK(parseBenchConfig("filters=none").name == "filters=none"); // unnamed: the spec is the name
    const BenchConfig defaults = parseBenchConfig("");
    CHECK(defaults.name == "default");
    CHECK(defaults.settings.hypotheses == FocusSettings{}.hypotheses);
    // The built-in set parses and starts with the baseline.
    const auto builtIn = builtInBenchConfigs();
    REQUIRE_FALSE(builtIn.empty());
    CHECK(parseBenchConfig(builtIn.front()).name == kBaselineName);
    for (const std::string& spec : builtIn) {
        CHECK_NOTHROW(parseBenchConfig(spec));
    }
}

TEST_CASE("a bad benchmark configuration names the spec, the key and the choices", "[tools][bench]") {
    CHECK_THROWS_WITH(parseBenchConfig("fast:scan=quick"), Contains("configuration 'fast:scan=quick'") &&
                                                               Contains("brute|early") &&
                                                               Contains("'quick'"));
    CHECK_THROWS_WITH(parseBenchConfig("speed=2"),
                      Contains("configuration 'speed=2'") && Contains("unknown option '--speed'"));
    CHECK_THROWS_WITH(parseBenchConfig("hypotheses"), Contains("needs a value"));
    CHECK_THROWS_WITH(parseBenchConfig("border=1"), Contains("takes no value"));
    CHECK_THROWS_WITH(parseBenchConfig("hypotheses=1"), Contains("hypotheses"));
    CHECK_THROWS_WITH(parseBenchConfig("filters=median+blur"), Contains("median|kuwahara|snn"));
    CHECK_THROWS_WITH(parseBenchConfig(":views=4"), Contains("empty name"));
    CHECK_THROWS_AS(parseBenchConfig("views=8"), UsageError);
}

TEST_CASE("the Pareto front keeps exactly the undominated points", "[tools][bench]") {
    // cost (ms), quality (dB)
    const std::vector<CostQuality> points{
        {10, 30}, // front: fastest
        {20, 35}, // front
        {25, 34}, // dominated by (20, 35)
        {40, 36}, // front: best
        {40, 36}, // equal to the previous one: also on the front
        {50, 36}, // dominated: slower, same quality
        {std::nan(""), 99},
    };
    const std::vector<bool> front = paretoFront(points);
    CHECK(front == std::vector<bool>{true, true, false, true, true, false, false});
    CHECK(paretoFront(std::vector<CostQuality>{}).empty());
}

TEST_CASE("baseline ratios and fronts are computed per dataset and stride", "[tools][bench]") {
    const auto row = [](const char* config, const char* dataset, double psnr, double ms) {
        BenchRow r;
        r.config = config;
        r.dataset = dataset;
        r.stride = 4;
        r.meanPsnr = psnr;
        r.gpuMsMedian = ms;
        return r;
    };
    std::vector<BenchRow> rows{row(kBaselineName, "a", 30.0, 100.0), row("fast", "a", 29.4, 50.0),
                               row(kBaselineName, "b", 40.0, 10.0), row("slow", "b", 39.0, 20.0)};
    compareWithinGroups(rows);
    CHECK(rows[1].speedupVsBaseline == Approx(2.0));
    CHECK(rows[1].psnrChangeVsBaselinePct == Approx(-2.0));
    CHECK(rows[0].onParetoFront);
    CHECK(rows[1].onParetoFront);
    CHECK(rows[3].speedupVsBaseline == Approx(0.5));
    CHECK_FALSE(rows[3].onParetoFront);            // dominated by its own group's baseline, not by group a
    CHECK(rows[1].pairedSpeedupVsBaseline == 0.0); // no samples: nothing to pair

    // The paired ratio is the median of the ratios within each round (2, 8, 2), not the ratio of the
    // medians (400 / 50 = 8): a round the machine slowed for both counts once.
    std::vector<BenchRow> drifting{row(kBaselineName, "a", 30.0, 400.0), row("half", "a", 30.0, 50.0)};
    drifting[0].gpuMsSamples = {100.0, 400.0, 400.0};
    drifting[1].gpuMsSamples = {50.0, 50.0, 200.0};
    compareWithinGroups(drifting);
    CHECK(drifting[1].speedupVsBaseline == Approx(8.0));
    CHECK(drifting[1].pairedSpeedupVsBaseline == Approx(2.0));
    // The fronts by GPU and by CPU time differ where the two disagree; onParetoFront follows the one asked
    // for.
    drifting[0].cpuMsSamples = {100.0, 100.0, 100.0}; // as costly as 'half' by CPU time, and better
    drifting[1].cpuMsSamples = {100.0, 100.0, 100.0};
    drifting[0].cpuMsMedian = drifting[1].cpuMsMedian = 100.0;
    drifting[1].meanPsnr = 29.0;
    compareWithinGroups(drifting, kBaselineName, CostMeasure::CpuTime);
    CHECK(drifting[1].pairedCpuSpeedupVsBaseline == Approx(1.0));
    CHECK(drifting[1].onGpuFront);       // 50 ms against 400: faster by GPU time
    CHECK_FALSE(drifting[1].onCpuFront); // same CPU time, lower PSNR
    CHECK_FALSE(drifting[1].onParetoFront);
    compareWithinGroups(drifting, kBaselineName, CostMeasure::GpuTime);
    CHECK(drifting[1].onParetoFront);
    drifting[1].gpuMsSamples.pop_back(); // not the same rounds: not paired
    compareWithinGroups(drifting);
    CHECK(drifting[1].pairedSpeedupVsBaseline == 0.0);
    std::vector<BenchRow> groupA(rows.begin(), rows.begin() + 2);
    compareWithinGroups(groupA, "fast"); // another reference: the ratios follow it
    CHECK(groupA[0].speedupVsBaseline == Approx(0.5));
    CHECK(groupA[1].speedupVsBaseline == Approx(1.0));
    CHECK_THROWS_WITH(compareWithinGroups(rows, "fast"), Contains("no 'fast'")); // group b has none
    rows.erase(rows.begin() + 2);
    CHECK_THROWS_WITH(compareWithinGroups(rows), Contains("no 'baseline'"));
}

TEST_CASE("plot ticks are round numbers covering the range", "[tools][plot]") {
    const std::vector<double> unit = niceTicks(0.0, 1.0, 5);
    REQUIRE(unit.size() == 6);
    for (std::size_t i = 0; i < unit.size(); ++i) {
        CHECK(unit[i] == Approx(0.2 * double(i)).margin(1e-12));
    }
    const std::vector<double> ticks = niceTicks(27.3, 31.9, 6);
    REQUIRE(ticks.size() >= 3);
    CHECK(ticks.front() >= 27.3);
    CHECK(ticks.back() <= 31.9);
    CHECK(ticks[1] - ticks[0] == Approx(1.0));
}

TEST_CASE("a scatter plot draws its points, front and labels", "[tools][plot]") {
    ScatterPanel panel{"title", "ms", "dB", {{1.0, 30.0, "a", false}, {2.0, 32.0, "b", true}}};
    const ImageRGBA8 image = renderScatterPanels(std::span(&panel, 1), 320, 200);
    CHECK(image.width == 320);
    CHECK(image.height == 200);
    int red = 0;
    int blue = 0;
    for (int i = 0; i < image.width * image.height; ++i) {
        const std::uint8_t* p = image.rgba.data() + std::size_t(i) * 4;
        red += p[0] > 180 && p[1] < 80 && p[2] < 80 ? 1 : 0;
        blue += p[2] > 150 && p[0] < 100 ? 1 : 0;
    }
    CHECK(red > 30);  // the front point, its ring and the legend dot
    CHECK(blue > 20); // the other point
}

TEST_CASE("lightfield bench focus writes its table, JSON, CSV and plot", "[tools][cli][bench]") {
    const auto root = test::freshFolder("cli-bench");
    const auto json = root / "bench.json";
    const auto csv = root / "bench.csv";
    const auto png = root / "bench.png";
    const auto run =
        test::runTool({"bench", "focus", LF_CONTENT_LAYERED, "--stride", "2", "--config",
                       "fewer:hypotheses=8,filters=kuwahara", "--repeats", "3", "--time-limit", "0.001",
                       "--json", json.string(), "--csv", csv.string(), "--png", png.string()},
                      root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("baseline") && Contains("fewer") && Contains("fetches/px"));

    const nlohmann::json rows = nlohmann::json::parse(test::readText(json));
    REQUIRE(rows.is_array());
    REQUIRE(rows.size() == 2); // the baseline is added to the one configuration given
    for (const auto& row : rows) {
        for (const char* key :
             {"config", "dataset", "stride", "mean_psnr", "gpu_ms_median", "gpu_ms_q1", "gpu_ms_q3",
              "speedup_vs_baseline", "paired_speedup_vs_baseline", "pareto_front"}) {
            INFO(key);
            CHECK(row.contains(key));
        }
        CHECK(row["stride"] == 2);
        CHECK(row["gpu_ms_median"].get<double>() > 0.0);
        CHECK(row["gpu_ms_q1"].get<double>() <= row["gpu_ms_median"].get<double>());
        CHECK(row["gpu_ms_q3"].get<double>() >= row["gpu_ms_median"].get<double>());
        CHECK(row["mean_psnr"].get<double>() > 20.0);
        // One timed render and one logged load per round: the 4 targets of stride 2 on a 5 x 5 grid, in
        // one repeat of the 3 asked for (the time limit stops it after the first).
        CHECK(row["gpu_ms_samples"].size() == 4);
        CHECK(row["load_samples"].size() == 4);
        CHECK(row["paired_speedup_vs_baseline"].get<double>() > 0.0);
        // The process' CPU time of the same renders: lavapipe's threads are this process', and any device's
        // render costs the host some recording and a readback.
        CHECK(row["cpu_ms_samples"].size() == 4);
        CHECK(row["cpu_ms_median"].get<double>() > 0.0);
        CHECK(row["paired_cpu_speedup_vs_baseline"].get<double>() > 0.0);
        CHECK(row["pareto_front"] ==
              (row["pareto_front_cost"] == "cpu ms" ? row["pareto_front_cpu"] : row["pareto_front_gpu"]));
    }
    CHECK(rows[0]["config"] == "baseline");
    CHECK(rows[0]["speedup_vs_baseline"] == 1.0);
    // 8 hypotheses scan a quarter of 32: faster on any device.
    CHECK(rows[1]["speedup_vs_baseline"].get<double>() > 1.5);
    CHECK(rows[1]["paired_cpu_speedup_vs_baseline"].get<double>() > 1.5);
    // The fastest configuration is always on the front.
    CHECK(rows[1]["pareto_front"] == true);
    // Rendering from a given map: counted from the shader, timed against the copy in the same run.
    REQUIRE(rows[0].contains("render_from_map"));
    CHECK(rows[0]["render_from_map"]["fetches_per_pixel"] == 5);
    CHECK(rows[0]["render_from_map"]["copy_ms"].get<double>() > 0.0);

    const std::string table = test::readText(csv);
    CHECK(table.rfind("config,spec,dataset,stride", 0) == 0);
    CHECK(std::count(table.begin(), table.end(), '\n') == 3);
    const ImageRGBA8 plot = loadImage(png);
    CHECK(plot.width > 100);
    CHECK(plot.height > 100);
}

TEST_CASE("lightfield bench rejects unknown benchmarks and bad configurations with status 2",
          "[tools][cli][bench]") {
    const auto root = test::freshFolder("cli-bench-errors");
    const auto unknown = test::runTool({"bench", "speed"}, root);
    CHECK(unknown.status == 2);
    CHECK_THAT(unknown.err, Contains("unknown benchmark 'speed'") && Contains("focus"));
    const auto bad = test::runTool({"bench", "focus", LF_CONTENT_LAYERED, "--config", "scan=fastest"}, root);
    CHECK(bad.status == 2);
    CHECK(bad.errorLines() == 1);
    CHECK_THAT(bad.err, Contains("scan must be one of"));
    const auto noReference = test::runTool(
        {"bench", "focus", LF_CONTENT_LAYERED, "--config", "a:hypotheses=8", "--baseline", "old"}, root);
    CHECK(noReference.status == 2);
    CHECK_THAT(noReference.err, Contains("--baseline old") && Contains("no configuration"));
    const auto missing = test::runTool({"bench", "focus", (root / "none").string()}, root);
    CHECK(missing.status == 1);
    CHECK(missing.errorLines() == 1);
}
