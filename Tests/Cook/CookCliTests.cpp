// lightfield cook, info, extract, and render/eval on an .lfa, run as a user runs them.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "TestGrids.hpp"
#include "Tools/ToolRunner.hpp"

#include <catch2/catch.hpp>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path cookedAsset(const std::filesystem::path& root,
                                  const std::vector<std::string>& options = {}) {
    writeLightFieldFolder(root / "lf",
                          makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(3, 3, 32, 32)));
    std::vector<std::string> arguments{"cook", (root / "lf").string(), (root / "lf.lfa").string()};
    arguments.insert(arguments.end(), options.begin(), options.end());
    const auto run = test::runTool(arguments, root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("wrote") && Contains("settings: codec="));
    return root / "lf.lfa";
}

} // namespace

TEST_CASE("lightfield cook writes an asset that info describes", "[tools][cook]") {
    const auto root = test::freshFolder("cli-cook-info");
    const auto asset = cookedAsset(root, {"--codec", "hevc", "--scheme", "gop:4", "--crf", "30",
                                          "--reference", "0,0", "--focus-maps", "--focus-map-scale", "1/4"});
    const lfa::Reader reader = lfa::Reader::open(asset);
    CHECK(reader.metadata().stream.codec == codec::VideoCodec::Hevc);
    CHECK(reader.metadata().stream.scheme == codec::Scheme::Gop);
    CHECK(reader.metadata().stream.gopLength == 4);
    CHECK(reader.focusMapWidth() == 8);
    const auto run = test::runTool({"info", asset.string()}, root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains(".lfa 1.1") && Contains("3 x 3 views") && Contains("hevc, gop-4") &&
                            Contains("crf=30") && Contains("packet bytes per view") &&
                            Contains("focus maps   4 cells of 8 x 8, 8-bit codes over") &&
                            Contains("vp9 single-I from cell 0") && Contains("every view decoded") &&
                            Contains("quality      expected loss not measured at these settings"));
    const auto playback =
        test::runTool({"info", asset.string(), "--playback", "--cache-mib", "1", "--frame-ms", "0"}, root);
    INFO(playback.err);
    CHECK(playback.status == 0);
    CHECK_THAT(playback.out,
               Contains("playback sweep: 4 cells") && Contains("16 requests") && Contains("peak"));
    // Folders keep working.
    CHECK(test::runTool({"info", (root / "lf").string()}, root).status == 0);
}

TEST_CASE("cook and info print the measured loss of the default quality", "[tools][cook]") {
    const auto root = test::freshFolder("cli-cook-quality");
    // The default, --quality auto: the CRF and bit depth this asset's sample chose, and what it measured.
    const auto asset = cookedAsset(root);
    const auto run = test::runTool({"info", asset.string()}, root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("quality=auto max-loss=0.50 crf=") && Contains(" sample-loss=") &&
                            Contains("quality      chosen by measurement: CRF ") &&
                            Contains("against the uncooked ones (target 0.50 dB"));
    // --quality fixed: the codec's CRF 26 / 4:4:4, docs/benchmarks.md "Cook quality"'s row.
    const auto fixed = test::runTool(
        {"cook", (root / "lf").string(), (root / "fixed.lfa").string(), "--quality", "fixed"}, root);
    INFO(fixed.err);
    REQUIRE(fixed.status == 0);
    CHECK_THAT(fixed.out, Contains("settings: codec=vp9 scheme=single-i crf=26 chroma=444") &&
                              Contains("quality: rendered novel views lose 5.88 dB on hci-cotton"));
    const auto info = test::runTool({"info", (root / "fixed.lfa").string()}, root);
    CHECK_THAT(info.out, Contains("quality      rendered novel views lose 5.88 dB on hci-cotton, 0.56 dB on "
                                  "lego, 0.32 dB on the bundled captures"));
    // --crf means a fixed quality; it does not go with auto, nor --max-loss with fixed.
    const auto both = test::runTool(
        {"cook", (root / "lf").string(), (root / "x.lfa").string(), "--quality", "auto", "--crf", "20"},
        root);
    CHECK(both.status == 2);
    CHECK_THAT(both.err, Contains("--crf gives a fixed quality"));
    const auto maxLoss = test::runTool(
        {"cook", (root / "lf").string(), (root / "x.lfa").string(), "--crf", "20", "--max-loss", "1"}, root);
    CHECK(maxLoss.status == 2);
    CHECK_THAT(maxLoss.err, Contains("--max-loss applies with --quality auto only"));
    CHECK_FALSE(std::filesystem::exists(root / "x.lfa"));
}

TEST_CASE("lightfield extract decodes one view to a PNG", "[tools][cook]") {
    const auto root = test::freshFolder("cli-extract");
    const auto asset = cookedAsset(root);
    const auto out = root / "view.png";
    const auto run = test::runTool({"extract", asset.string(), "--view", "2,1", out.string()}, root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    const ImageRGBA8 view = loadImage(out);
    CHECK(view.width == 32);
    CHECK(view.height == 32);
    const ImageRGBA8 original = loadImage(root / "lf" / "1_2.png");
    CHECK(psnr(toFloat(view), toFloat(original)) > 28.0);

    const auto verify =
        test::runTool({"cook", (root / "lf").string(), (root / "verified.lfa").string(), "--verify"}, root);
    INFO(verify.err);
    CHECK(verify.status == 0);
    CHECK_THAT(verify.out, Contains("verify: decoded views against the inputs: mean PSNR"));

    const auto outside = test::runTool({"extract", asset.string(), "--view", "3,0", out.string()}, root);
    CHECK(outside.status == 1);
    CHECK(outside.errorLines() == 1);
    CHECK_THAT(outside.err, Contains("view 3,0 is outside the 3 x 3 grid"));
}

TEST_CASE("lightfield render and eval accept an .lfa as their dataset", "[tools][cook]") {
    const auto root = test::freshFolder("cli-render-lfa");
    const auto asset = cookedAsset(root);
    const auto render = test::runTool({"render", asset.string(), "--view", "0.5,0.5", "--out",
                                       (root / "out").string(), "--backend", "cpu", "--hypotheses", "8"},
                                      root);
    INFO(render.err);
    REQUIRE(render.status == 0);
    CHECK(std::filesystem::exists(root / "out" / "view_0.5_0.5.png"));
    const auto eval = test::runTool(
        {"eval", asset.string(), "--stride", "2", "--backend", "cpu", "--hypotheses", "8"}, root);
    INFO(eval.err);
    CHECK(eval.status == 0);
    CHECK_THAT(eval.out, Contains("mean"));
    const auto flipped = test::runTool(
        {"render", asset.string(), "--view", "1,1", "--out", (root / "out").string(), "--flip-rows"}, root);
    CHECK(flipped.status == 2);
    CHECK_THAT(flipped.err, Contains("an .lfa stores its views in order"));
}

TEST_CASE("lightfield cook and info give one clear error line for bad input", "[tools][cook]") {
    const auto root = test::freshFolder("cli-cook-errors");
    const auto asset = cookedAsset(root);
    auto bytes = test::readBytes(asset);
    bytes[100] ^= 0xff; // inside the header
    test::writeBytes(root / "bad.lfa", bytes);
    const auto bad = test::runTool({"info", (root / "bad.lfa").string()}, root);
    CHECK(bad.status == 1);
    CHECK(bad.errorLines() == 1);
    CHECK_THAT(bad.err, Contains("bad.lfa: header checksum mismatch"));
    const auto scheme =
        test::runTool({"cook", (root / "lf").string(), (root / "x.lfa").string(), "--scheme", "gop"}, root);
    CHECK(scheme.status == 2);
    CHECK_THAT(scheme.err, Contains("--scheme expects single-i, all-i, gop:N or one-gop"));
    const auto missing = test::runTool({"cook", (root / "nope").string(), (root / "x.lfa").string()}, root);
    CHECK(missing.status == 1);
    CHECK(missing.errorLines() == 1);
    CHECK_FALSE(std::filesystem::exists(root / "x.lfa"));
}

TEST_CASE(
    "lightfield cook --choose-quality, --shard and --merge: the merge equals the whole (auto) cook, bad "
    "parts are refused",
    "[tools][cook][shard]") {
    const auto root = test::freshFolder("cli-cook-shards");
    const auto whole = cookedAsset(root);
    const std::string views = (root / "lf").string();
    const std::string choice = (root / "q.txt").string();
    const auto chose =
        test::runTool({"cook", views, choice, "--choose-quality", "--depfile", choice + ".d"}, root);
    INFO(chose.err);
    REQUIRE(chose.status == 0);
    CHECK_THAT(chose.out, Contains("wrote the quality choice") && Contains("choosing quality"));
    CHECK_THAT(test::readText(choice + ".d"), Contains("2_2.png")); // the 3 x 3 sample: the whole grid
    for (const char* k : {"1/2", "2/2"}) {
        const std::string part = (root / (std::string("p") + k[0] + ".lfp")).string();
        const auto shard = test::runTool(
            {"cook", views, part, "--shard", k, "--quality-from", choice, "--depfile", part + ".d"}, root);
        INFO(shard.err);
        REQUIRE(shard.status == 0);
        CHECK_THAT(shard.out, Contains(std::string("wrote shard ") + k) && Contains("quality=auto"));
        CHECK_THAT(shard.out, !Contains("choosing quality"));         // it read the choice
        CHECK_THAT(test::readText(part + ".d"), Contains("1_1.png")); // the reference: every shard reads it
    }
    const auto chooseShard =
        test::runTool({"cook", views, choice, "--choose-quality", "--shard", "1/2"}, root);
    CHECK(chooseShard.status == 2);
    CHECK_THAT(chooseShard.err, Contains("--choose-quality writes only the quality choice"));
    const auto mismatched = test::runTool(
        {"cook", views, (root / "x.lfa").string(), "--quality-from", choice, "--max-loss", "1"}, root);
    CHECK(mismatched.status == 1);
    CHECK(mismatched.errorLines() == 1);
    CHECK_THAT(mismatched.err, Contains("q.txt' was chosen for 'quality=auto max-loss=0.5 "));
    CHECK_FALSE(std::filesystem::exists(root / "x.lfa"));
    const std::string p1 = (root / "p1.lfp").string(), p2 = (root / "p2.lfp").string();
    const std::string merged = (root / "merged.lfa").string();
    const auto info = test::runTool({"info", p1}, root);
    CHECK(info.status == 0);
    CHECK_THAT(info.out, Contains("shard 1 of 2"));

    const auto duplicate = test::runTool({"cook", "--merge", p1, p1, p2, merged}, root);
    CHECK(duplicate.status == 1);
    CHECK(duplicate.errorLines() == 1);
    CHECK_THAT(duplicate.err, Contains("p1.lfp: is shard 1 of 2 again"));
    const auto missing = test::runTool({"cook", "--merge", p2, merged}, root);
    CHECK(missing.status == 1);
    CHECK_THAT(missing.err, Contains("shard 1 of 2 is missing"));
    CHECK_FALSE(std::filesystem::exists(merged));

    const auto usage = test::runTool({"cook", "--merge", p1, p2, merged, "--crf", "20"}, root);
    CHECK(usage.status == 2);
    CHECK_THAT(usage.err, Contains("--merge takes no cook settings"));
    const auto usageChoice =
        test::runTool({"cook", "--merge", p1, p2, merged, "--quality-from", choice}, root);
    CHECK(usageChoice.status == 2);
    CHECK_THAT(usageChoice.err, Contains("--merge takes no cook settings"));
    const auto scheme = test::runTool({"cook", views, p1, "--shard", "1/2", "--scheme", "all-i"}, root);
    CHECK(scheme.status == 2);
    CHECK_THAT(scheme.err, Contains("--shard needs --scheme single-i"));
    const auto badShard = test::runTool({"cook", views, p1, "--shard", "3/2"}, root);
    CHECK(badShard.status == 2);
    CHECK_THAT(badShard.err, Contains("needs 1 <= K <= N"));

    const auto merge = test::runTool({"cook", "--merge", p2, p1, merged}, root);
    INFO(merge.err);
    REQUIRE(merge.status == 0);
    CHECK_THAT(merge.out, Contains("merged 2 parts"));
    CHECK(test::readBytes(merged) == test::readBytes(whole));
}
