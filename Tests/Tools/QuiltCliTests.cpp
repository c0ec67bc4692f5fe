// lightfield quilt and lightfield lenticular through the real binary (issue 14 items 1-3): the quilt's
// file name and size, the printed focus, ghost width and time, the panel image, and bad input named.
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Codec/VideoFileReader.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "Tools/ToolRunner.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

// A 5 x 3 grid of 32 x 24 views with a dominant plane (disparity 0.5).
std::string smallLightField(const std::filesystem::path& root) {
    GridMetadata grid;
    grid.columns = 5;
    grid.rows = 3;
    grid.width = 32;
    grid.height = 24;
    grid.focusRange = FocusRange{-1.0f, 1.5f};
    writeLightFieldFolder(root / "lf", makeSyntheticLightField(layeredScene(32, 24), grid));
    return (root / "lf").string();
}

// A small panel (64 x 48) so the interleave and the edge-energy scan stay quick; `drop` leaves a field out,
// `replace` = {field, text} writes one field's value as given.
std::string calibrationFile(const std::filesystem::path& root, const std::string& name,
                            const std::string& drop = "", std::pair<std::string, std::string> replace = {}) {
    const std::vector<std::pair<std::string, std::string>> fields{{"pitch", "{\"value\": 58.4}"},
                                                                  {"slope", "{\"value\": -7.1}"},
                                                                  {"center", "{\"value\": 0.37}"},
                                                                  {"DPI", "{\"value\": 324}"},
                                                                  {"screenW", "64"},
                                                                  {"screenH", "48"},
                                                                  {"flipImageX", "0"}};
    std::string json = "{";
    for (const auto& [field, value] : fields) {
        if (field == drop)
            continue;
        json += (json.size() > 1 ? ", \"" : "\"") + field +
                "\": " + (field == replace.first ? replace.second : value);
    }
    test::writeText(root / name, json + "}");
    return (root / name).string();
}

void requireError(const test::ToolRun& run, int status, const std::string& mentions) {
    INFO("stderr: " << run.err);
    CHECK(run.status == status);
    CHECK(run.errorLines() == 1);
    CHECK_THAT(run.err, Contains(mentions));
}

} // namespace

TEST_CASE("lightfield quilt: a custom layout, both autofocus methods, the panel image",
          "[tools][cli][display]") {
    const auto root = test::freshFolder("cli-quilt");
    const std::string folder = smallLightField(root);
    const std::string calibration = calibrationFile(root, "device.json");
    const auto run = test::runTool(
        {"quilt", folder, "--layout", "4x2", "--out", (root / "scene.png").string(), "--autofocus",
         "ghost,edges", "--autofocus-hypotheses", "11", "--calibration", calibration, "--lenticular",
         (root / "panel.png").string(), "--backend", "cpu", "--hypotheses", "8"},
        root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("autofocus ghost: focus") && Contains("autofocus edges: focus") &&
                            Contains("zero-parallax plane:") && Contains("ghost width median") &&
                            Contains(" ms"));
    // Custom layout: tiles of the views' size, the aspect theirs; the suffix says so.
    const ImageRGBA8 quilt = loadImage(root / "scene_qs4x2a1.33333.png");
    CHECK(quilt.width == 4 * 32);
    CHECK(quilt.height == 2 * 24);
    const ImageRGBA8 panel = loadImage(root / "panel.png");
    CHECK(panel.width == 64);
    CHECK(panel.height == 48);

    // The quilt written is what `lightfield lenticular` reads; its layout comes from the name, and the GPU
    // pass gives the CPU reference's bits.
    const auto gpu =
        test::runTool({"lenticular", (root / "scene_qs4x2a1.33333.png").string(), "--calibration",
                       calibration, "--out", (root / "gpu.png").string(), "--device", "cpu"},
                      root);
    INFO(gpu.err);
    REQUIRE(gpu.status == 0);
    CHECK_THAT(gpu.out, Contains("quilt 4 x 2 views (8)") && Contains("interleave on"));
    const auto reference =
        test::runTool({"lenticular", (root / "scene_qs4x2a1.33333.png").string(), "--calibration",
                       calibration, "--out", (root / "cpu.png").string(), "--reference"},
                      root);
    REQUIRE(reference.status == 0);
    CHECK_THAT(reference.out, Contains("CPU reference"));
    CHECK((loadImage(root / "gpu.png").rgba == loadImage(root / "cpu.png").rgba));
    CHECK((loadImage(root / "cpu.png").rgba == panel.rgba));
}

TEST_CASE("lightfield quilt: a preset gives the device's quilt and name; --focus skips the autofocus",
          "[tools][cli][display]") {
    const auto root = test::freshFolder("cli-quilt-preset");
    const std::string folder = smallLightField(root);
    const auto run = test::runTool({"quilt", folder, "--preset", "portrait", "--focus", "0.5", "--out",
                                    (root / "p.png").string(), "--backend", "cpu", "--hypotheses", "4"},
                                   root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("zero-parallax plane: 0.5 px (--focus)") && Contains("quilt portrait"));
    CHECK_THAT(run.out, !Contains("autofocus ghost"));
    const ImageRGBA8 quilt = loadImage(root / "p_qs8x6a0.75.png");
    CHECK(quilt.width == 3360);
    CHECK(quilt.height == 3360);
}

TEST_CASE("lightfield quilt along a camera path writes an MP4 of the path's quilts",
          "[tools][cli][display]") {
    const auto root = test::freshFolder("cli-quilt-video");
    const std::string folder = smallLightField(root);
    const std::vector<std::string> common{"--layout",  "3x2", "--focus",      "0.25",
                                          "--backend", "cpu", "--hypotheses", "4"};
    auto quilt = [&](std::vector<std::string> extra) {
        std::vector<std::string> args{"quilt", folder};
        args.insert(args.end(), common.begin(), common.end());
        args.insert(args.end(), extra.begin(), extra.end());
        return test::runTool(args, root);
    };
    // 3 frames, the rig moving from the top row to the bottom one; the 3 x 2 tiles of 32 x 24 are 96 x 48.
    const auto run = quilt({"--frames", "3", "--path-rows", "0,2", "--out", (root / "walk.mp4").string()});
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("path: 3 frames, row 0 -> 2") && Contains("3 frames, 24 fps"));
    const std::vector<ImageRGBA8> frames = codec::readVideoFrames(root / "walk_qs3x2a1.33333.mp4");
    REQUIRE(frames.size() == 3);
    CHECK(frames[0].width == 96);
    CHECK(frames[0].height == 48);
    // Each frame is the quilt of its row (the PNG of that row, through a lossy 4:2:0 video).
    for (const auto& [frame, row] : {std::pair{0, "0"}, std::pair{2, "2"}}) {
        const std::string png = (root / (std::string("row") + row + ".png")).string();
        REQUIRE(quilt({"--row", row, "--out", png}).status == 0);
        const ImageRGBA8 still = loadImage(root / (std::string("row") + row + "_qs3x2a1.33333.png"));
        INFO("frame " << frame);
        CHECK(psnr(toFloat(frames[std::size_t(frame)]), toFloat(still)) >
              26.0); // x264 CRF 18 on fine texture
        const ImageRGBA8& other = frames[std::size_t(2 - frame)];
        CHECK(psnr(toFloat(frames[std::size_t(frame)]), toFloat(still)) >
              psnr(toFloat(other), toFloat(still)) + 1.0); // the path really moves
    }

    // Odd quilt sides are padded at the right and the top for 4:2:0 video; the tiles stay in place.
    const auto odd = quilt(
        {"--frames", "2", "--path-rows", "0,1", "--tile", "17x13", "--out", (root / "odd.mp4").string()});
    INFO(odd.err);
    REQUIRE(odd.status == 0);
    const std::vector<ImageRGBA8> padded = codec::readVideoFrames(root / "odd_qs3x2a1.30769.mp4");
    REQUIRE(padded.size() == 2);
    CHECK(padded[0].width == 52);
    CHECK(padded[0].height == 26);

    requireError(quilt({"--frames", "3", "--out", (root / "a.png").string()}), 2, "give --out NAME.mp4");
    requireError(quilt({"--path-rows", "0,2", "--out", (root / "b.mp4").string()}), 2,
                 "--frames N of at least 2");
    requireError(quilt({"--frames", "2", "--path-rows", "0,5", "--out", (root / "c.mp4").string()}), 1,
                 "path row 5 is outside the grid's rows 0..2");
    CHECK_FALSE(std::filesystem::exists(root / "c_qs3x2a1.33333.mp4"));
}

TEST_CASE("lightfield quilt and lenticular: bad options and calibrations are named",
          "[tools][cli][display]") {
    const auto root = test::freshFolder("cli-quilt-errors");
    const std::string folder = smallLightField(root);
    const std::string out = (root / "q.png").string();
    const auto quilt = [&](std::vector<std::string> extra) {
        std::vector<std::string> args = {"quilt",     folder, "--out",        out,
                                         "--backend", "cpu",  "--hypotheses", "4"};
        args.insert(args.end(), extra.begin(), extra.end());
        return test::runTool(args, root);
    };
    requireError(quilt({}), 2, "--preset");
    requireError(quilt({"--preset", "portrait", "--layout", "4x2"}), 2, "--preset sets the whole quilt");
    requireError(quilt({"--preset", "huge"}), 2, "--preset must be one of portrait|");
    requireError(quilt({"--layout", "0x2"}), 2, "--layout");
    requireError(quilt({"--layout", "20x20"}), 2, "--layout");
    requireError(quilt({"--layout", "4x2", "--lenticular", (root / "l.png").string()}), 2,
                 "--lenticular needs --calibration");
    requireError(quilt({"--layout", "4x2", "--autofocus", "edges"}), 2, "needs --calibration");
    requireError(quilt({"--layout", "4x2", "--autofocus", "sharpest"}), 2, "ghost|ghost-centre|edges");
    requireError(test::runTool({"quilt", folder, "--layout", "4x2", "--focus", "0", "--backend", "cpu",
                                "--out", (root / "x_qs8x6a0.75.png").string()},
                               root),
                 2, "names another quilt than qs4x2a1.33333");
    requireError(quilt({"--layout", "4x2", "--calibration", calibrationFile(root, "nopitch.json", "pitch")}),
                 1, "field 'pitch' is missing");
    requireError(quilt({"--layout", "4x2", "--calibration",
                        calibrationFile(root, "badslope.json", "", {"slope", "\"steep\""})}),
                 1, "'slope'");
    requireError(quilt({"--layout", "4x2", "--calibration", (root / "none.json").string()}), 1, "none.json");
    CHECK_FALSE(std::filesystem::exists(root / "q_qs4x2a1.33333.png")); // nothing written by a refused run

    ImageRGBA8 plain(64, 48);
    writePng(root / "plain.png", plain);
    const std::string good = calibrationFile(root, "good.json");
    const auto lenticular = [&](std::vector<std::string> args) {
        args.insert(args.begin(), "lenticular");
        return test::runTool(args, root);
    };
    requireError(lenticular({(root / "plain.png").string(), "--calibration", good, "--out",
                             (root / "o.png").string(), "--reference"}),
                 2, "give --layout CxR");
    requireError(lenticular({(root / "plain.png").string(), "--out", (root / "o.png").string()}), 2,
                 "--calibration");
    requireError(lenticular({(root / "plain.png").string(), "--layout", "4x2", "--calibration",
                             calibrationFile(root, "nodpi.json", "DPI"), "--out", (root / "o.png").string(),
                             "--reference"}),
                 1, "field 'DPI' is missing");
    requireError(lenticular({(root / "plain.png").string(), "--layout", "4x2", "--calibration",
                             calibrationFile(root, "badw.json", "", {"screenW", "\"wide\""}), "--out",
                             (root / "o.png").string(), "--reference"}),
                 1, "'screenW'");
    requireError(lenticular({(root / "missing.png").string(), "--layout", "4x2", "--calibration", good,
                             "--out", (root / "o.png").string(), "--reference"}),
                 1, "missing.png");
    CHECK_FALSE(std::filesystem::exists(root / "o.png"));
}
