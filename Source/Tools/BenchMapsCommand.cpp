// lightfield bench maps: the stored focus maps' bytes against the views' packets, and the precomputed-mode
// novel views from them against those from float maps (docs/benchmarks.md "Focus maps", BenchMaps.hpp).
#include "Codec/FfmpegLog.hpp"
#include "Cook/CookSettings.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/BenchMaps.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <cstdio>

namespace lf::tools {

namespace {

struct BenchMapsArguments {
    std::vector<std::string> datasets;
    LoadOptions load;
    int stride = 4;
    std::optional<int> divisor;
    std::optional<std::string> json;
};

Command declare(BenchMapsArguments& a) {
    Command command(
        "lightfield bench maps", "stored focus maps: bytes against the views, quality against float maps",
        "Cooks every dataset with --focus-maps and reports the views' packet bytes, the stored maps'\n"
        "bytes and what the 1.0 float32 section would take; then, with the stride-K protocol in\n"
        "precomputed mode, synthesises each target from its four uncompressed input views with its\n"
        "cell's float map (full resolution) and with the map as the cook stores it, and reports both\n"
        "mean PSNRs: their difference is what storing the maps costs.");
    command.arguments("DATASET", a.datasets, "light field folders").required();
    command.integer("stride", "K", a.stride, {2, 64}, "the stride-K protocol")
        .choice("focus-map-scale", a.divisor, mapScaleNames(),
                "the stored maps' resolution relative to the view")
        .defaultText("1/4, the cook's")
        .outputFile("json", a.json, "write the rows as a JSON array");
    addDatasetOptions(command, a.load);
    return command;
}

int run(const BenchMapsArguments& a) {
    codec::limitFfmpegLogToErrors();
    std::vector<MapBenchRow> rows;
    for (const std::string& dataset : a.datasets) {
        std::fprintf(stderr, "bench maps: %s\n", dataset.c_str());
        rows.push_back(benchFocusMaps(dataset, a.load, a.stride,
                                      a.divisor.value_or(cook::CookSettings{}.focusMapDivisor)));
    }
    std::fputs(mapBenchTable(rows).c_str(), stdout);
    if (a.json) {
        writeTextFileAtomically(*a.json, mapBenchJson(rows));
    }
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> benchMapsCommand() {
    return std::make_unique<cli::DeclaredCommand<BenchMapsArguments>>(declare, run);
}

} // namespace lf::tools
