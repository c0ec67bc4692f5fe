// lightfield info: what the loader makes of a folder (grid, view size, metadata), for checking a
// dataset's flips and range before rendering it; for an .lfa file, what the asset holds (LfaInfo).
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/LightFieldLoader.hpp"
#include "Asset/ViewNaming.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/GridReport.hpp"
#include "Tools/LfaInfo.hpp"
#include "Tools/LfaPlayback.hpp"

#include <cmath>
#include <cstdio>

namespace lf::tools {

namespace {

struct InfoArguments {
    std::string dataset;
    LoadOptions load;
    float cacheMiB = 64.0f;
    bool playback = false;
    float frameMs = 4.0f;
};

Command declare(InfoArguments& a) {
    Command command("lightfield info", "print a light field folder's or an .lfa's metadata",
                    "Loads a light field folder and prints its grid, view size and metadata after the\n"
                    "folder's lightfield.json / parameters.cfg and the overrides given here. For an\n"
                    ".lfa asset: its format version, metadata, codec, sizes, per-view packet sizes\n"
                    "and the memory playback needs.");
    addDatasetArgument(command, a.dataset);
    addDatasetOptions(command, a.load);
    command.section("asset")
        .number("cache-mib", "M", a.cacheMiB, {0.0, 65536.0},
                "the view cache budget the playback memory line assumes")
        .flag("playback", a.playback, "also measure a playback sweep over every cell through the view cache")
        .number("frame-ms", "MS", a.frameMs, {0.0, 1000.0}, "the renderer's time per cell in the sweep");
    return command;
}

const char* yesNo(bool value) {
    return value ? "yes" : "no";
}

int run(const InfoArguments& a) {
    const std::string& folder = a.dataset;
    if (lfa::looksLikePartial(folder)) {
        printPartialInfo(folder);
        return 0;
    }
    if (isAssetFile(folder)) {
        printLfaInfo(folder, a.cacheMiB);
        if (a.playback) {
            printPlaybackSweep(folder, a.cacheMiB, a.frameMs);
        }
        return 0;
    }
    const LightField lightField = loadDataset(folder, a.load);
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

} // namespace

std::unique_ptr<cli::Subcommand> infoCommand() {
    return std::make_unique<cli::DeclaredCommand<InfoArguments>>(declare, run);
}

} // namespace lf::tools
