// lightfield info: what the loader makes of a folder (grid, view size, metadata), for checking a
// dataset's flips and range before rendering it; for an .lfa file, what the asset holds (LfaInfo).
#include "Asset/LightFieldLoader.hpp"
#include "Asset/ViewNaming.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/GridReport.hpp"
#include "Tools/LfaInfo.hpp"
#include "Tools/LfaPlayback.hpp"
#include "Tools/ValueParsing.hpp"

#include <cmath>
#include <cstdio>

namespace lf::tools {

namespace {

ArgumentParser infoParser() {
    ArgumentParser parser("lightfield info", "DATASET [options]",
                          "Loads a light field folder and prints its grid, view size and metadata after the\n"
                          "folder's lightfield.json / parameters.cfg and the overrides given here. For an\n"
                          ".lfa asset: its format version, metadata, codec, sizes, per-view packet sizes\n"
                          "and the memory playback needs.");
    parser.positional("DATASET", "light field folder (see docs/datasets.md) or .lfa asset");
    addDatasetOptions(parser);
    parser.section("asset")
        .option("cache-mib", "M", "the view cache budget the playback memory line assumes (default 64)")
        .flag("playback", "also measure a playback sweep over every cell through the view cache")
        .option("frame-ms", "MS", "the renderer's time per cell in the sweep, 0..1000 (default 4)");
    return parser;
}

const char* yesNo(bool value) {
    return value ? "yes" : "no";
}

} // namespace

int runInfo(std::span<const std::string> arguments) {
    const ArgumentParser parser = infoParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    const std::string folder = parsed.positionals[0];
    if (isAssetFile(folder)) {
        const auto cache = parsed.value("cache-mib");
        const float cacheMiB = cache ? parseFloat("cache-mib", *cache, 0.0f, 65536.0f) : 64.0f;
        printLfaInfo(folder, cacheMiB);
        if (parsed.has("playback")) {
            const auto frame = parsed.value("frame-ms");
            printPlaybackSweep(folder, cacheMiB,
                               frame ? parseFloat("frame-ms", *frame, 0.0f, 1000.0f) : 4.0f);
        }
        return 0;
    }
    const LightField lightField = loadDataset(folder, readLoadOptions(parsed));
    const GridMetadata& g = lightField.grid;
    const DetectedViews detected = detectViews(folder);

    std::printf("dataset      %s\n", folder.c_str());
    std::printf("naming       %s (%zu view files)\n", namingName(detected.scheme), detected.files.size());
    std::printf("grid         %d x %d views (%d)\n", g.columns, g.rows, g.viewCount());
    printCameraMetadata(g);
    std::printf("flipped      columns %s, rows %s\n", yesNo(g.flipColumns), yesNo(g.flipRows));
    const double mib = double(g.viewCount()) * g.width * g.height * 4.0 / (1024.0 * 1024.0);
    std::printf("decoded      %.1f MiB RGBA8\n", mib);
    return 0;
}

} // namespace lf::tools
