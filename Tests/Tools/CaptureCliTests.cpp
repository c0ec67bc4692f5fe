// lightfield capture through the real binary: usage errors (status 2), bad scenes (status 1, one error line
// naming the file), and a small capture with its files.
#include "Core/TestFiles.hpp"
#include "Scene/SceneFixtures.hpp"
#include "ToolRunner.hpp"

#include <catch2/catch.hpp>

using namespace lf;
using Catch::Matchers::Contains;

TEST_CASE("lightfield capture: usage, bad scenes and a small capture", "[tools][cli][capture]") {
    const auto root = test::freshFolder("cli-capture");
    test::testScene().write(root / "scene.glb", scene::GltfLayout::Binary);

    const auto help = test::runTool({"capture", "--help"}, root);
    CHECK(help.status == 0);
    CHECK_THAT(help.out, Contains("usage: lightfield capture") && Contains("--overlap"));

    const auto noOut = test::runTool({"capture", (root / "scene.glb").string()}, root);
    CHECK(noOut.status == 2);
    CHECK(noOut.errorLines() == 1);

    const auto badPose = test::runTool(
        {"capture", (root / "scene.glb").string(), "--out", (root / "out").string(), "--off-plane", "1,2"},
        root);
    CHECK(badPose.status == 2);
    CHECK_THAT(badPose.err, Contains("--off-plane"));

    const auto missing =
        test::runTool({"capture", (root / "absent.gltf").string(), "--out", (root / "out").string()}, root);
    CHECK(missing.status == 1);
    CHECK(missing.errorLines() == 1);
    CHECK_THAT(missing.err, Contains("absent.gltf"));

    const auto noCamera = test::runTool(
        {"capture", (root / "scene.glb").string(), "--out", (root / "out").string(), "--camera", "nobody"},
        root);
    CHECK(noCamera.status == 1);
    CHECK_THAT(noCamera.err, Contains("'nobody'"));

    const auto run = test::runTool(
        {"capture", (root / "scene.glb").string(), "--out", (root / "out").string(), "--grid", "3x3",
         "--size", "32x24", "--supersample", "1", "--on-plane", "0.5,0.5", "--off-plane", "0,0,0.2,5,0"},
        root);
    INFO(run.err);
    REQUIRE(run.status == 0);
    CHECK_THAT(run.out, Contains("distance") && Contains("(estimated)") && Contains("spacing"));
    CHECK(std::filesystem::exists(root / "out" / "lightfield" / "lightfield.json"));
    CHECK(std::filesystem::exists(root / "out" / "lightfield" / "2_2.png"));
    CHECK(std::filesystem::exists(root / "out" / "depth" / "1_1.pfm"));
    CHECK(std::filesystem::exists(root / "out" / "ground_truth" / "on_plane_0.png"));
    CHECK(std::filesystem::exists(root / "out" / "ground_truth" / "off_plane_0.png"));
    CHECK(std::filesystem::exists(root / "out" / "capture.json"));
}
