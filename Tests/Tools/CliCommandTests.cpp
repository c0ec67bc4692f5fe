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

TEST_CASE("lightfield compare --json holds both backends within the stated tolerance", "[tools][cli][gpu]") {
    const auto root = test::freshFolder("cli-compare");
    const auto folder = root / "layered";
    REQUIRE(test::runTool(
                {"synth", folder.string(), "--scene", "layered", "--grid", "3x3", "--size", "48x48"}, root)
                .status == 0);
    const auto jsonPath = root / "compare.json";
    const auto run = test::runTool({"compare", folder.string(), "--device", "cpu", "--repeat", "1",
                                    "--hypotheses", "16", "--json", jsonPath.string()},
                                   root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("view 0.5,0.5") && Contains("verdict: within tolerance"));

    const nlohmann::json json = nlohmann::json::parse(test::readText(jsonPath));
    for (const char* key : {"dataset", "device", "settings", "tolerance", "views", "within_tolerance"}) {
        INFO(key);
        CHECK(json.contains(key));
    }
    CHECK(json["settings"]["hypotheses"] == 16);
    CHECK(json["tolerance"]["max_beyond_1_step"] == 0.03);
    CHECK(json["tolerance"]["max_beyond_3_steps"] == 0.005);
    CHECK(json["tolerance"]["min_psnr_db"] == 50.0);
    REQUIRE(json["views"].size() == 1);
    const nlohmann::json& view = json["views"][0];
    for (const char* key : {"column", "row", "max_abs_diff_255", "psnr_between_db", "beyond_1_step",
                            "beyond_3_steps", "gpu_ms_median", "cpu_ms_median", "cpu_over_gpu"}) {
        INFO(key);
        CHECK(view.contains(key));
    }
    CHECK(view["column"] == 0.5); // the centre of the central cell of a 3 x 3 grid
    CHECK(view["row"] == 0.5);
    CHECK(view["cpu_ms_median"].get<double>() > 0.0);
    CHECK(json["within_tolerance"] == true);

    // The verdict is not an error: a view outside the grid is.
    const auto outside = test::runTool({"compare", folder.string(), "--view", "5,5"}, root);
    CHECK(outside.status == 1);
    CHECK(outside.errorLines() == 1);
}

TEST_CASE("lightfield bench node times the node's focus modes and reports memory", "[tools][cli]") {
    const auto root = test::freshFolder("cli-bench-node");
    const auto folder = syntheticFolder(root, layeredScene(32, 32), 3, 32);
    const auto json = root / "node.json";
    const auto run = test::runTool({"bench", "node", folder.string(), "--fov", "0.8", "--d0", "3", "--repeat",
                                    "1", "--hypotheses", "8", "--device", "cpu", "--json", json.string()},
                                   root);
    INFO(run.out << run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("live") && Contains("precomputed") && Contains("hybrid"));
    const nlohmann::json report = nlohmann::json::parse(test::readText(json));
    for (const char* mode : {"live", "precomputed", "hybrid"})
        CHECK(report["modes"][mode]["gpu_ms"].get<double>() > 0.0);
    // Live pyramid: (8 / 4 coarse + 2 x 4 + 1 refined) hypotheses x 5 taps x 4 views; 4 reprojection steps x
    // 4 texels precomputed.
    CHECK(report["scan"] == "pyramid");
    CHECK(report["modes"]["live"]["focus_fetches"].get<double>() == 220.0);
    CHECK(report["modes"]["precomputed"]["focus_fetches"].get<double>() == 16.0);
    CHECK(report["asset_memory"]["views_bytes"].get<std::uint64_t>() == 9u * 32u * 32u * 4u);
    CHECK(report["asset_memory"]["coarse_views_bytes"].get<std::uint64_t>() == 9u * 16u * 16u * 8u);
    CHECK(report["asset_memory"]["cell_map_bytes"].get<std::uint64_t>() == 4u * 32u * 32u * 4u);
    // Two focus maps and the pyramid's half-resolution one.
    CHECK(report["instance_memory_bytes"].get<std::uint64_t>() == 2u * 32u * 32u * 4u + 16u * 16u * 4u);
}

TEST_CASE("lightfield node-render writes a frame of a proxy seen by a camera", "[tools][cli]") {
    const auto root = test::freshFolder("cli-node-render");
    const auto folder = syntheticFolder(root, layeredScene(32, 32), 3, 32);
    const auto png = root / "box.png";
    const auto pfm = root / "box.pfm";
    const auto run =
        test::runTool({"node-render", folder.string(), "--fov",        "0.8",         "--d0",     "3",
                       "--proxy",     "box",           "--eye",        "0.2,0.1,0.5", "--target", "0,0,-1.5",
                       "--size",      "40x30",         "--hypotheses", "8",           "--device", "cpu",
                       "--out",       png.string(),    "--depth-out",  pfm.string()},
                      root);
    INFO(run.out << run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("box proxy"));
    const ImageRGBA8 image = loadImage(png);
    CHECK(image.width == 40);
    CHECK(image.height == 30);
    const ImageF depth = readPfm(pfm);
    int drawn = 0;
    for (float value : depth.data)
        drawn += value < 1.0f ? 1 : 0;
    CHECK(drawn > 40 * 30 / 10); // the box covers part of the frame and wrote its depth
    const auto bad = test::runTool({"node-render", folder.string(), "--out", png.string()}, root);
    CHECK(bad.status == 1);
    CHECK_THAT(bad.err, Contains("needs the capture field of view"));
}

TEST_CASE("lightfield render takes a filter chain and a depth of field", "[tools][cli]") {
    const auto root = test::freshFolder("cli-render-filters");
    const auto folder = syntheticFolder(root, layeredScene(48, 48), 3, 48);
    const auto sharp = root / "sharp";
    const auto blurred = root / "blurred";
    const std::vector<std::string> common{"render",    folder.string(), "--view",       "0.5,0.5",
                                          "--backend", "cpu",           "--hypotheses", "8"};
    auto withOut = [&](const std::filesystem::path& out, std::vector<std::string> extra) {
        std::vector<std::string> arguments = common;
        arguments.insert(arguments.end(), {"--out", out.string()});
        arguments.insert(arguments.end(), extra.begin(), extra.end());
        return test::runTool(arguments, root);
    };
    const auto plain = withOut(sharp, {"--filters", "kuwahara,snn"});
    INFO(plain.err);
    REQUIRE(plain.status == 0);
    // Focus on the background (-1): the rectangles in front are blurred, so the views differ.
    const auto dof = withOut(blurred, {"--filters", "kuwahara,snn", "--dof", "-1,0.2,4"});
    INFO(dof.err);
    REQUIRE(dof.status == 0);
    CHECK_THAT(dof.out, Contains("depth of field"));
    CHECK(loadImage(sharp / "view_0.5_0.5.png").rgba != loadImage(blurred / "view_0.5_0.5.png").rgba);

    const auto badFilter = withOut(root / "bad", {"--filters", "median,blur"});
    CHECK(badFilter.status == 2);
    CHECK_THAT(badFilter.err, Contains("median|kuwahara|snn"));
    const auto badDof = withOut(root / "bad", {"--dof", "1"});
    CHECK(badDof.status == 2);
    CHECK_THAT(badDof.err, Contains("FOCUS,RANGE"));
}
