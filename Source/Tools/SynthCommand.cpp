// lightfield synth: a procedural light field folder with exact ground truth (Asset/SyntheticScene.hpp),
// used for the bundled content and for tests that must not depend on downloaded datasets.
#include "Asset/LightFieldLoader.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <array>
#include <cstdio>
#include <limits>
#include <optional>
#include <tuple>

namespace lf::tools {

namespace {

// What a generated folder may decode to: the bundled content is ~6 MiB; this guards against typos
// like --size 25600x25600, not against real use.
constexpr unsigned long long kMaxSynthBytes = 2ull << 30;

enum class SceneKind { Plane, Layered };
constexpr std::array kSceneNames{std::pair{SceneKind::Plane, std::string_view("plane")},
                                 std::pair{SceneKind::Layered, std::string_view("layered")}};

struct SynthArguments {
    std::string out;
    SceneKind scene = SceneKind::Plane;
    int columns = 5, rows = 5;
    int width = 256, height = 256;
    std::optional<float> disparity;
    std::optional<int> seed;
};

Command declare(SynthArguments& a) {
    Command command("lightfield synth", "write a synthetic light field folder",
                    "Writes a synthetic light field folder ({row}_{col}.png and lightfield.json) that\n"
                    "`lightfield render`, `eval` and the loader read back. Disparities are exact, so\n"
                    "quality measurements on it have a known answer.");
    command.argument("OUT", a.out, "output folder (created; an existing one must be a light field folder)")
        .choice("scene", a.scene, cli::NameTable<SceneKind>(kSceneNames),
                "plane: one textured plane; layered: a background and two overlapping rectangles")
        .required()
        .size("grid", "SxT", a.columns, a.rows, {kMinGridSide, kMaxGridSide}, "columns x rows of views")
        .size("size", "WxH", a.width, a.height, {16, 4096}, "view size in px")
        .number("disparity", "D", a.disparity, {-64.0, 64.0},
                "disparity of the plane scene in px per column step")
        .defaultText("0.5")
        .integer("seed", "N", a.seed, {0, std::numeric_limits<int>::max()}, "texture seed")
        .defaultText("the scene's own")
        .check([&a] {
            if (a.scene != SceneKind::Plane && a.disparity) {
                throw UsageError("--disparity applies to --scene plane only");
            }
        });
    return command;
}

int run(const SynthArguments& a) {
    GridMetadata grid;
    grid.columns = a.columns;
    grid.rows = a.rows;
    grid.width = a.width;
    grid.height = a.height;
    const unsigned long long bytes = 4ull * (unsigned long long)(grid.columns) *
                                     (unsigned long long)(grid.rows) * (unsigned long long)(grid.width) *
                                     (unsigned long long)(grid.height);
    if (bytes > kMaxSynthBytes) {
        fail(Errc::InvalidArgument, "a ", grid.columns, " x ", grid.rows, " grid of ", grid.width, " x ",
             grid.height, " views is ", bytes >> 20, " MiB, more than the ", kMaxSynthBytes >> 20,
             " MiB synth writes");
    }
    const bool plane = a.scene == SceneKind::Plane;
    const SyntheticScene scene =
        plane ? planeScene(a.disparity.value_or(0.5f), std::uint64_t(a.seed.value_or(1)))
              : layeredScene(grid.width, grid.height, std::uint64_t(a.seed.value_or(7)));
    const LightField lightField = makeSyntheticLightField(scene, grid);
    writeLightFieldFolder(a.out, lightField);
    std::printf("wrote %s: %s scene, %d x %d views of %d x %d px\n", a.out.c_str(),
                plane ? "plane" : "layered", grid.columns, grid.rows, grid.width, grid.height);
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> synthCommand() {
    return std::make_unique<cli::DeclaredCommand<SynthArguments>>(declare, run);
}

} // namespace lf::tools
