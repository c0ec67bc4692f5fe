// The subcommands doing their job on small synthetic folders with the CPU backend (fast on 2 cores).
#include "Asset/LightFieldLoader.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Core/ImageIO.hpp"
#include "Core/TestFiles.hpp"
#include "Tools/ToolRunner.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path syntheticFolder(const std::filesystem::path& root, const SyntheticScene& scene,
                                      int side, int size) {
    GridMetadata grid;
    grid.columns = side;
    grid.rows = side;
    grid.width = size;
    grid.height = size;
    const std::filesystem::path folder = root / "lf";
    writeLightFieldFolder(folder, makeSyntheticLightField(scene, grid));
    return folder;
}

} // namespace

TEST_CASE("lightfield render writes the view, the focus map and its false colour", "[tools][cli]") {
    const auto root = test::freshFolder("cli-render");
    const auto folder = syntheticFolder(root, layeredScene(64, 64), 3, 64);
    const auto out = root / "out";
    const auto run = test::runTool({"render", folder.string(), "--view", "0.5,0.5", "--view", "1,2", "--out",
                                    out.string(), "--backend", "cpu", "--hypotheses", "16"},
                                   root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("view 0.5,0.5") && Contains("total"));
    for (const std::string suffix : {"0.5_0.5", "1_2"}) {
        const ImageRGBA8 view = loadImage(out / ("view_" + suffix + ".png"));
        CHECK(view.width == 64);
        CHECK(view.height == 64);
        const ImageF map = readPfm(out / ("focus_" + suffix + ".pfm"));
        CHECK(map.width == 64);
        CHECK(map.channels == 1);
        // Every focus value is a hypothesis of the scene's range [-1, 1.5].
        for (float d : map.data) {
            CHECK((d >= -1.0f && d <= 1.5f));
        }
        CHECK(loadImage(out / ("focus_" + suffix + ".png")).width == 64);
    }

    // A reduced map and a fixed focus: the map is written at the map resolution, constant.
    const auto blend = test::runTool({"render", folder.string(), "--view", "1.5,1.5", "--out", out.string(),
                                      "--backend", "cpu", "--focus", "0.25", "--map-scale", "1/4"},
                                     root);
    REQUIRE(blend.status == 0);
    const ImageF map = readPfm(out / "focus_1.5_1.5.pfm");
    CHECK(map.width == 16);
    CHECK(map.at(3, 7) == 0.25f);
}

TEST_CASE("lightfield eval --json reports the protocol's figures", "[tools][cli]") {
    const auto root = test::freshFolder("cli-eval");
    const auto folder = syntheticFolder(root, planeScene(0.5f), 5, 48);
    const auto jsonPath = root / "eval.json";
    const auto run = test::runTool({"eval", folder.string(), "--stride", "2", "--backend", "cpu", "--json",
                                    jsonPath.string(), "--hypotheses", "8"},
                                   root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("mean"));

    const nlohmann::json json = nlohmann::json::parse(test::readText(jsonPath));
    for (const char* key : {"dataset", "stride", "method", "settings", "device", "backend", "mean_psnr",
                            "mean_ssim", "cpu_ms_median", "targets"}) {
        INFO(key);
        CHECK(json.contains(key));
    }
    CHECK_FALSE(json.contains("gpu_ms_median")); // a CPU time is never labelled as GPU time
    CHECK(json["stride"] == 2);
    CHECK(json["backend"] == "cpu");
    CHECK(json["method"] == "perpixel");
    CHECK(json["settings"]["hypotheses"] == 8);
    REQUIRE(json["targets"].size() == 4);
    CHECK(json["targets"][0]["column"] == 1);
    CHECK(json["targets"][0]["row"] == 1);
    CHECK(json["targets"][3]["column"] == 3);
    CHECK(json["mean_psnr"].get<double>() > 40.0);
    CHECK(json["mean_ssim"].get<double>() > 0.98);
    CHECK(json["cpu_ms_median"].get<double>() > 0.0);
}

TEST_CASE("lightfield synth writes a folder the loader reads, and info describes it", "[tools][cli]") {
    const auto root = test::freshFolder("cli-synth");
    const auto folder = root / "layered";
    const auto run = test::runTool(
        {"synth", folder.string(), "--scene", "layered", "--grid", "4x3", "--size", "40x24"}, root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    const LightField lightField = loadLightField(folder);
    CHECK(lightField.grid.columns == 4);
    CHECK(lightField.grid.rows == 3);
    CHECK(lightField.grid.width == 40);
    CHECK(lightField.grid.height == 24);

    // Writing again over our own folder is fine; over someone else's folder it is not.
    CHECK(test::runTool({"synth", folder.string(), "--scene", "plane", "--grid", "2x2", "--size", "16x16"},
                        root)
              .status == 0);
    std::filesystem::create_directories(root / "theirs");
    test::writeText(root / "theirs" / "thesis.txt", "precious");
    const auto refused = test::runTool({"synth", (root / "theirs").string(), "--scene", "plane"}, root);
    CHECK(refused.status == 1);
    CHECK(refused.errorLines() == 1);

    const auto info = test::runTool({"info", folder.string(), "--range", "-2,3"}, root);
    REQUIRE(info.status == 0);
    CHECK_THAT(info.out, Contains("2 x 2 views") && Contains("16 x 16 px") && Contains("-2 .. 3"));
}
