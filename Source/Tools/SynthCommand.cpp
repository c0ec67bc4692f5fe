// lightfield synth: a procedural light field folder with exact ground truth (Asset/SyntheticScene.hpp),
// used for the bundled content and for tests that must not depend on downloaded datasets.
#include "Asset/LightFieldLoader.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/ArgumentParser.hpp"
#include "Tools/Commands.hpp"
#include "Tools/ValueParsing.hpp"

#include <cstdio>
#include <limits>
#include <optional>
#include <tuple>

namespace lf::tools {

namespace {

// What a generated folder may decode to: the bundled content is ~6 MiB; this guards against typos
// like --size 25600x25600, not against real use.
constexpr unsigned long long kMaxSynthBytes = 2ull << 30;

ArgumentParser synthParser() {
    ArgumentParser parser("lightfield synth", "OUT --scene plane|layered [--grid SxT] [--size WxH] [options]",
                          "Writes a synthetic light field folder ({row}_{col}.png and lightfield.json) that\n"
                          "`lightfield render`, `eval` and the loader read back. Disparities are exact, so\n"
                          "quality measurements on it have a known answer.");
    parser.positional("OUT", "output folder (created; an existing one must be a light field folder)")
        .option("scene", "plane|layered",
                "one textured plane, or a background and two overlapping rectangles")
        .option("grid", "SxT", "columns x rows of views, 2..64 each (default 5x5)")
        .option("size", "WxH", "view size in px, 16..4096 each (default 256x256)")
        .option("disparity", "D", "disparity of the plane scene in px per column step (default 0.5)")
        .option("seed", "N", "texture seed (default: the scene's own)");
    return parser;
}

} // namespace

int runSynth(std::span<const std::string> arguments) {
    const ArgumentParser parser = synthParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    const auto sceneText = parsed.value("scene");
    if (!sceneText) {
        throw UsageError("'lightfield synth' needs --scene plane|layered");
    }
    const bool plane = parseChoice("scene", *sceneText, "plane|layered") == 0;
    GridMetadata grid;
    grid.columns = grid.rows = 5;
    grid.width = grid.height = 256;
    if (const auto text = parsed.value("grid")) {
        std::tie(grid.columns, grid.rows) = parseSize("grid", *text, kMaxGridSide);
        if (grid.columns < kMinGridSide || grid.rows < kMinGridSide) {
            throw UsageError("--grid expects at least " + std::to_string(kMinGridSide) + "x" +
                             std::to_string(kMinGridSide) + " views, got '" + *text + "'");
        }
    }
    if (const auto text = parsed.value("size")) {
        std::tie(grid.width, grid.height) = parseSize("size", *text, 4096);
        if (grid.width < 16 || grid.height < 16) {
            throw UsageError("--size expects each side in 16..4096, got '" + *text + "'");
        }
    }
    const unsigned long long bytes = 4ull * (unsigned long long)(grid.columns) *
                                     (unsigned long long)(grid.rows) * (unsigned long long)(grid.width) *
                                     (unsigned long long)(grid.height);
    if (bytes > kMaxSynthBytes) {
        fail(Errc::InvalidArgument, "a ", grid.columns, " x ", grid.rows, " grid of ", grid.width, " x ",
             grid.height, " views is ", bytes >> 20, " MiB, more than the ", kMaxSynthBytes >> 20,
             " MiB synth writes");
    }
    if (!plane && parsed.has("disparity")) {
        throw UsageError("--disparity applies to --scene plane only");
    }
    const float disparity =
        parsed.has("disparity") ? parseFloat("disparity", *parsed.value("disparity"), -64, 64) : 0.5f;
    std::optional<std::uint64_t> seed;
    if (const auto text = parsed.value("seed")) {
        seed = std::uint64_t(parseInt("seed", *text, 0, std::numeric_limits<int>::max()));
    }

    const SyntheticScene scene = plane ? planeScene(disparity, seed.value_or(1))
                                       : layeredScene(grid.width, grid.height, seed.value_or(7));
    const LightField lightField = makeSyntheticLightField(scene, grid);
    writeLightFieldFolder(parsed.positionals[0], lightField);
    std::printf("wrote %s: %s scene, %d x %d views of %d x %d px\n", parsed.positionals[0].c_str(),
                plane ? "plane" : "layered", grid.columns, grid.rows, grid.width, grid.height);
    return 0;
}

} // namespace lf::tools
