// Bad input to the real binary: every case prints exactly one "lightfield: error:" line that names the
// problem and exits non-zero (2 for bad usage, 1 for bad data), and nothing crashes.
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Core/ImageIO.hpp"
#include "Core/TestFiles.hpp"
#include "Tools/ToolRunner.hpp"

#include <catch2/catch.hpp>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

// A small valid folder ({row}_{col}.png + lightfield.json) to break in different ways.
std::filesystem::path smallFolder(const std::filesystem::path& root, int columns = 3, int rows = 3) {
    GridMetadata grid;
    grid.columns = columns;
    grid.rows = rows;
    grid.width = 32;
    grid.height = 32;
    const std::filesystem::path folder = root / "lf";
    writeLightFieldFolder(folder, makeSyntheticLightField(planeScene(0.5f), grid));
    return folder;
}

void requireOneError(const test::ToolRun& run, int status, const std::string& mentions) {
    INFO("stderr: " << run.err);
    CHECK(run.status == status);
    CHECK(run.errorLines() == 1);
    CHECK(run.stderrLines() == 1);
    CHECK_THAT(run.err, Contains(mentions));
}

} // namespace

TEST_CASE("lightfield: missing, empty and non-light-field folders", "[tools][cli]") {
    const auto root = test::freshFolder("cli-folders");
    requireOneError(test::runTool({"info", (root / "missing").string()}, root), 1, "does not exist");
    std::filesystem::create_directories(root / "empty");
    requireOneError(test::runTool({"render", (root / "empty").string(), "--view", "1,1", "--out",
                                   (root / "o").string(), "--backend", "cpu"},
                                  root),
                    1, "is empty");
    std::filesystem::create_directories(root / "odd");
    test::writeBytes(root / "odd" / "picture.png", test::pngHeaderOnly(8, 8));
    test::writeText(root / "odd" / "notes.txt", "hello");
    const auto run = test::runTool({"info", (root / "odd").string()}, root);
    requireOneError(run, 1, "odd");
}

TEST_CASE("lightfield: broken views are named", "[tools][cli]") {
    const auto root = test::freshFolder("cli-views");

    SECTION("missing view") {
        const auto folder = smallFolder(root);
        std::filesystem::remove(folder / "1_1.png");
        requireOneError(test::runTool({"info", folder.string()}, root), 1, "1_1.png");
    }
    SECTION("mixed sizes") {
        const auto folder = smallFolder(root);
        writePng(folder / "0_1.png", ImageRGBA8(16, 32));
        requireOneError(test::runTool({"info", folder.string()}, root), 1, "mixed image sizes");
    }
    SECTION("unreadable file") {
        const auto folder = smallFolder(root);
        test::writeText(folder / "2_2.png", "not a png at all");
        requireOneError(test::runTool({"eval", folder.string(), "--stride", "2", "--backend", "cpu"}, root),
                        1, "2_2.png");
    }
    SECTION("truncated file") {
        const auto folder = smallFolder(root);
        test::writeBytes(folder / "1_2.png", test::pngHeaderOnly(32, 32));
        requireOneError(test::runTool({"info", folder.string()}, root), 1, "1_2.png");
    }
    SECTION("absurd grid size implied by the names") {
        const auto folder = smallFolder(root);
        writePng(folder / "999_999.png", ImageRGBA8(32, 32));
        std::filesystem::remove(folder / "lightfield.json");
        requireOneError(test::runTool({"info", folder.string()}, root), 1, "grid");
    }
}

TEST_CASE("lightfield: bad option values", "[tools][cli]") {
    const auto root = test::freshFolder("cli-options");
    const auto folder = smallFolder(root).string();
    const std::string out = (root / "out").string();

    requireOneError(
        test::runTool({"render", folder, "--view", "99,99", "--out", out, "--backend", "cpu"}, root), 1,
        "99,99");
    requireOneError(test::runTool({"render", folder, "--view", "1;1", "--out", out}, root), 2, "--view");
    requireOneError(test::runTool({"eval", folder, "--stride", "0"}, root), 2, "--stride");
    requireOneError(test::runTool({"eval", folder, "--stride", "x"}, root), 2, "--stride");
    requireOneError(test::runTool({"eval", folder, "--stride", "4", "--backend", "cpu"}, root), 1,
                    "stride 4");
    requireOneError(
        test::runTool({"render", folder, "--view", "1,1", "--out", out, "--map-scale", "3"}, root), 2,
        "--map-scale");
    requireOneError(
        test::runTool({"render", folder, "--view", "1,1", "--out", out, "--hypotheses", "1"}, root), 2,
        "--hypotheses");
    requireOneError(test::runTool({"render", folder, "--view", "1,1", "--out", out, "--range", "2,1"}, root),
                    2, "--range");
    requireOneError(
        test::runTool({"render", folder, "--view", "1,1", "--out", out, "--backend", "vulkan"}, root), 2,
        "--backend");
    requireOneError(test::runTool({"render", folder, "--view", "1,1", "--out", out, "--saddle=abc"}, root), 2,
                    "--saddle");
    requireOneError(test::runTool({"render", folder, "--out", out}, root), 2, "--view");
    requireOneError(test::runTool({"render", folder, "--view"}, root), 2, "needs a value");
    requireOneError(
        test::runTool({"synth", (root / "s").string(), "--scene", "layered", "--grid", "100000x100000"},
                      root),
        2, "--grid");
    requireOneError(test::runTool({"synth", (root / "s").string(), "--scene", "cube"}, root), 2, "--scene");
    requireOneError(test::runTool({"eval", folder, "--stride", "2", "--frobnicate"}, root), 2,
                    "--frobnicate");
    requireOneError(test::runTool({"eval", folder, "--stride", "2", "--backend", "cpu", "--json",
                                   (root / "no" / "such" / "x.json").string()},
                                  root),
                    1, "x.json");
    requireOneError(test::runTool({"transmogrify"}, root), 2, "unknown command");
    requireOneError(test::runTool({"info"}, root), 2, "DATASET");
    requireOneError(test::runTool({"info", folder, "extra"}, root), 2, "extra");
}

TEST_CASE("lightfield: bad focus scan options name the option and its choices", "[tools][cli]") {
    const auto root = test::freshFolder("cli-scan-options");
    const auto folder = smallFolder(root).string();
    const std::string out = (root / "out").string();
    const auto render = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = {"render", folder, "--view", "1,1", "--out", out, "--backend", "cpu"};
        args.insert(args.end(), extra.begin(), extra.end());
        return test::runTool(args, root);
    };
    requireOneError(render({"--scan", "fast"}), 2, "--scan must be one of brute|early|");
    requireOneError(render({"--dispersion", "std"}), 2, "variance|range|erange|mad");
    requireOneError(render({"--colour", "hsv"}), 2, "rgb|yuv|y|wyuv");
    requireOneError(render({"--edges", "wrap"}), 2, "clamp|mirror|blend|alternate");
    requireOneError(render({"--early-steps", "0"}), 2, "--early-steps");
    requireOneError(render({"--scan", "gradient", "--saddle"}), 1, "saddle and border detection need");
}

TEST_CASE("lightfield: --help for the tool and every subcommand exits 0", "[tools][cli]") {
    const auto root = test::freshFolder("cli-help");
    const auto tool = test::runTool({"--help"}, root);
    CHECK(tool.status == 0);
    CHECK_THAT(tool.out, Contains("usage: lightfield"));
    for (const std::string command : {"render", "eval", "synth", "info", "capture"}) {
        INFO(command);
        const auto run = test::runTool({command, "--help"}, root);
        CHECK(run.status == 0);
        CHECK(run.err.empty());
        CHECK_THAT(run.out, Contains("usage: lightfield " + command));
    }
    // No command at all is a usage error that still shows the commands.
    const auto none = test::runTool({}, root);
    CHECK(none.status == 2);
    CHECK_THAT(none.err, Contains("commands:"));
}
