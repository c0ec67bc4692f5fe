// Depth warping for 3D displays (thesis Eq. 4.17-4.19): points stay on their camera rays while their depth
// range shrinks by k about the focus distance; a capture with the warp sees the same picture from the
// reference camera with a narrower depth (and so disparity) range.
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Scene/Capture.hpp"
#include "Scene/DepthWarp.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/SceneAnimation.hpp"
#include "SceneFixtures.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace lf;
using namespace lf::scene;

TEST_CASE("Eq. 4.17-4.19 pull points along their rays towards the focus depth", "[scene][warp]") {
    const DepthWarp warp{0.5, 4.0};
    // Depth 10 -> 0.5 (10 - 4) + 4 = 7; x and y scale by 7/10, so x/z (the pixel) stays.
    const glm::vec3 far = warpCameraPoint({2.0f, -1.0f, -10.0f}, warp);
    CHECK(far.z == Approx(-7.0f));
    CHECK(far.x == Approx(1.4f));
    CHECK(far.y == Approx(-0.7f));
    // Depth 2 -> 3: nearer points move back.
    CHECK(warpCameraPoint({0.0f, 1.0f, -2.0f}, warp).z == Approx(-3.0f));
    // The focus depth stays put; k = 1 changes nothing; points behind the camera are left alone.
    CHECK(warpCameraPoint({1.0f, 2.0f, -4.0f}, warp) == glm::vec3(1.0f, 2.0f, -4.0f));
    CHECK(warpCameraPoint({1.0f, 2.0f, -9.0f}, DepthWarp{1.0, 4.0}).z == Approx(-9.0f));
    CHECK(warpCameraPoint({1.0f, 2.0f, 3.0f}, warp) == glm::vec3(1.0f, 2.0f, 3.0f));
    CHECK_THROWS_WITH(validate(DepthWarp{0.0, 4.0}), Catch::Contains("factor 0 is not in (0, 1]"));
    CHECK_THROWS_WITH(validate(DepthWarp{1.5, 4.0}), Catch::Contains("factor 1.5"));
    CHECK_THROWS_WITH(validate(DepthWarp{0.5, -1.0}), Catch::Contains("focus distance"));
}

TEST_CASE("a warped capture keeps the reference view and compresses its depth range", "[scene][warp][gpu]") {
    const auto folder = test::freshFolder("scene-warp");
    test::testScene().write(folder / "scene.glb", GltfLayout::Binary);
    const Scene scene = loadGltf(folder / "scene.glb");
    gpu::Context context(test::testContextOptions());
    CaptureSettings settings;
    settings.columns = 3;
    settings.rows = 3;
    settings.width = 64;
    settings.height = 48;
    settings.supersample = 1;
    settings.distance = 3.5;
    settings.reference = cameraOfNode(scene, scene.firstCameraNode(), worldTransformsAt(scene, -1, 0.0f));
    const CaptureReport plain = captureLightField(context, scene, settings, folder / "plain");
    settings.depthWarp = 0.25;
    const CaptureReport warped = captureLightField(context, scene, settings, folder / "warped");

    // Eq. 4.17 on the extremes: z' = k (z - d) + d. Only vertices are warped exactly (triangles between
    // them stay flat), so the big floor's far end is close, not exact.
    const double k = 0.25, d = 3.5;
    CHECK(warped.nearestDepth == Approx(k * (plain.nearestDepth - d) + d).epsilon(0.05));
    CHECK(warped.farthestDepth == Approx(k * (plain.farthestDepth - d) + d).epsilon(0.1));
    CHECK(warped.farthestDepth - warped.nearestDepth < 0.4 * (plain.farthestDepth - plain.nearestDepth));
    const FocusRange before = *plain.grid.focusRange;
    const FocusRange after = *warped.grid.focusRange;
    CHECK(after.max - after.min < 0.5f * (before.max - before.min));

    // From the reference camera (the centre view) the picture is the same: every vertex stays on its ray.
    const ImageRGBA8 a = loadImage(folder / "plain" / "lightfield" / "1_1.png");
    const ImageRGBA8 b = loadImage(folder / "warped" / "lightfield" / "1_1.png");
    const double centrePsnr = psnr(toFloat(a), toFloat(b));
    INFO("centre view PSNR " << centrePsnr << " dB");
    CHECK(centrePsnr > 25.0);

    std::ifstream stream(folder / "warped" / "capture.json");
    const nlohmann::json json = nlohmann::json::parse(stream);
    CHECK(json["depth_warp"]["factor"] == Approx(0.25));
    CHECK(json["depth_warp"]["focus_distance"] == Approx(3.5));
    test::requireNoValidationErrors(context);
}
