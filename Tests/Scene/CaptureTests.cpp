// Capture (thesis §3.7): the spacing equations against hand-computed values, the screen-space distance
// estimate, and a captured light field that is consistent with direct renders and with its own metadata.
#include "Asset/FolderViewDepth.hpp"
#include "Asset/LightFieldLoader.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/TestFiles.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Scene/Capture.hpp"
#include "Scene/CaptureGrid.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/SceneAnimation.hpp"
#include "Scene/SceneRasteriser.hpp"
#include "SceneFixtures.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace lf;
using namespace lf::scene;
using Catch::Matchers::Contains;

TEST_CASE("grid spacing follows Eq. 3.9-3.18 (hand-computed)", "[scene][capture]") {
    // fh = 90 deg (tan 45 = 1), 200 x 100 px: tan(fv/2) = 0.5 (Eq. 3.9). d = 10 m, o = 2 m:
    // sh = 2*1*10 - 2 = 18, sv = 2*0.5*10 - 2 = 8 (Eq. 3.16, 3.17); d1 = d - o / (2 tan) = 9 and 8
    // (Eq. 3.14).
    const double quarter = std::acos(0.0);
    const GridSpacing a = optimalGridSpacing(quarter, 200, 100, 10.0, 2.0);
    REQUIRE(a.horizontal == Approx(18.0));
    REQUIRE(a.vertical == Approx(8.0));
    REQUIRE(a.verticalFov == Approx(2.0 * std::atan(0.5)));
    REQUIRE(a.overlapStartH == Approx(9.0));
    REQUIRE(a.overlapStartV == Approx(8.0));

    // fh = 60 deg, 16:9, d = 5 m, o = 0.5 m: sh = 2 tan30 * 5 - 0.5 = 5.27350, sv = 2 tan30 * 9/16 * 5 - 0.5.
    const double sixty = std::acos(0.5); // pi / 3
    const GridSpacing b = optimalGridSpacing(sixty, 1920, 1080, 5.0, 0.5);
    REQUIRE(b.horizontal == Approx(5.2735027));
    REQUIRE(b.vertical == Approx(2.7475953));
    // Eq. 3.18: the overlap left by the spacing is the same in both axes.
    const double tanH = std::tan(sixty / 2.0), tanV = tanH * 1080.0 / 1920.0;
    REQUIRE(2.0 * tanH * 5.0 - b.horizontal == Approx(0.5));
    REQUIRE(2.0 * tanV * 5.0 - b.vertical == Approx(0.5));

    // An overlap as a fraction of the short side: 0.9 of the 10 m-high extent at 10 m.
    REQUIRE(overlapFromFraction(0.9, quarter, 200, 100, 10.0) == Approx(9.0));
    REQUIRE(overlapFromFraction(0.0, quarter, 200, 100, 10.0) == 0.0);

    // No positive spacing: an overlap as large as the vertical extent.
    REQUIRE_THROWS_WITH(optimalGridSpacing(quarter, 200, 100, 10.0, 10.0), Contains("not smaller"));
    REQUIRE_THROWS_WITH(optimalGridSpacing(quarter, 200, 100, -1.0, 1.0), Contains("distance"));
    REQUIRE_THROWS_WITH(overlapFromFraction(1.0, quarter, 200, 100, 10.0), Contains("fraction"));
}

TEST_CASE("scene distance is the mean visible position along the view axis", "[scene][capture]") {
    ImageF positions(4, 2, 4, 0.0f); // w = 0: no geometry
    Camera camera = lookAt(glm::vec3(1.0f, 2.0f, 3.0f), glm::vec3(1.0f, 2.0f, -10.0f), 0.8f);
    const float depths[] = {4.0f, 6.0f, 4.0f, 6.0f};
    for (int i = 0; i < 4; ++i) {
        float* p = positions.pixel(i, 0);
        p[0] = 1.0f + float(i) * 0.3f; // lateral offsets do not change the distance
        p[1] = 2.0f;
        p[2] = 3.0f - depths[i];
        p[3] = depths[i];
    }
    REQUIRE(estimateSceneDistance(positions, camera) == Approx(5.0));
    // A camera turned 90 degrees to look along -X sees the same points at x - 1 along its axis.
    camera = lookAt(glm::vec3(5.0f, 2.0f, 0.0f), glm::vec3(-5.0f, 2.0f, 0.0f), 0.8f);
    REQUIRE(estimateSceneDistance(positions, camera) == Approx(5.0 - (1.0 + 0.45)));
    REQUIRE_THROWS_WITH(estimateSceneDistance(ImageF(4, 2, 4, 0.0f), camera), Contains("no geometry"));
}

TEST_CASE("a captured light field matches direct renders and its metadata", "[scene][capture][gpu]") {
    const auto folder = test::freshFolder("scene-capture");
    test::testScene().write(folder / "scene.glb", GltfLayout::Binary);
    const Scene scene = loadGltf(folder / "scene.glb");
    gpu::Context context(test::testContextOptions());
    const auto world = worldTransformsAt(scene, -1, 0.0f);

    CaptureSettings settings;
    settings.columns = 3;
    settings.rows = 3;
    settings.width = 48;
    settings.height = 32;
    settings.supersample = 1;
    settings.overlapFraction = 0.8;
    settings.reference = cameraOfNode(scene, scene.firstCameraNode(), world);
    settings.groundTruth = {{"on", true, {0.5f, 1.5f}}, {"off", false, {}, {0.1f, 0.0f, 0.5f}, 10.0f, -5.0f}};
    const CaptureReport report = captureLightField(context, scene, settings, folder / "out");
    REQUIRE(report.distanceEstimated);
    REQUIRE(report.distance > 1.0);
    REQUIRE(report.distance < 10.0);

    // The folder reads back with the grid the capture chose.
    const LightField lightField = loadLightField(folder / "out" / "lightfield");
    REQUIRE(lightField.grid.columns == 3);
    REQUIRE(lightField.grid.spacingX == Approx(report.spacing.horizontal));
    REQUIRE(lightField.grid.spacingY == Approx(report.spacing.vertical));
    REQUIRE(lightField.grid.fovX == Approx(horizontalFov(settings.reference.yfov, 48.0f, 32.0f)));
    REQUIRE(lightField.grid.focusRange);

    // A captured view equals a direct render of the scene from that grid camera.
    SceneRasteriser rasteriser(context, scene);
    auto target = rasteriser.createTarget(48, 32);
    const Camera corner = cameraInAssetFrame(settings.reference, gridPosition(report.grid, 2.0f, 0.0f));
    const RenderedFrame direct = rasteriser.render(*target, corner, world, Lighting{}, true);
    REQUIRE(direct.colour.rgba == lightField.view(2, 0).rgba);
    // The on-plane ground truth is the render at its continuous grid position.
    const Camera between = cameraInAssetFrame(settings.reference, gridPosition(report.grid, 0.5f, 1.5f));
    REQUIRE(rasteriser.render(*target, between, world, Lighting{}).colour.rgba ==
            loadImage(folder / "out" / "ground_truth" / "on.png").rgba);

    // Disparity is spacing * fx / depth: a surface point of view (1, 1) at depth z reappears in view (2, 1)
    // d = sx fx / z pixels to the left, at the same depth.
    const ImageF centre = readPfm(folder / "out" / "depth" / "1_1.pfm");
    const ImageF right = readPfm(folder / "out" / "depth" / "1_2.pfm");
    const double fx = lightField.grid.focalLengthX();
    int matched = 0, tried = 0;
    double maxDisparity = 0.0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x) {
            const float z = centre.at(x, y);
            if (z <= 0.0f)
                continue;
            const double d = lightField.grid.spacingX * fx / z;
            maxDisparity = std::max(maxDisparity, d);
            const int xr = int(std::lround(double(x) - d));
            if (xr < 0 || xr >= 48)
                continue;
            ++tried;
            matched += std::abs(right.at(xr, y) - z) < 0.05f * z ? 1 : 0;
        }
    REQUIRE(tried > 300);
    REQUIRE(matched > tried * 9 / 10); // the rest are occlusion boundaries
    REQUIRE(maxDisparity > 1.0);
    // The folder carries the same depth itself (depth/{row}_{col}.pfm), read back as each view's disparity.
    const auto disparity = readFolderViewDisparity(folder / "out" / "lightfield", lightField.grid);
    REQUIRE(disparity);
    REQUIRE(disparity->maps.size() == 9);
    const ImageF& centreDisparity = disparity->maps[4];
    int background = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 48; ++x) {
            const float z = centre.at(x, y);
            background += z > 0.0f ? 0 : 1;
            REQUIRE(centreDisparity.at(x, y) == Approx(z > 0.0f ? lightField.grid.spacingX * fx / z : 0.0));
        }
    REQUIRE(background > 0);
    // The focus range spans the disparities of the nearest surface of any view and the background (0).
    float nearest = 1e30f, farthest = 0.0f;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            for (float z :
                 readPfm(folder / "out" / "depth" / (std::to_string(r) + "_" + std::to_string(c) + ".pfm"))
                     .data)
                if (z > 0.0f) {
                    nearest = std::min(nearest, z);
                    farthest = std::max(farthest, z);
                }
    REQUIRE(double(lightField.grid.focusRange->max) == Approx(lightField.grid.spacingX * fx / nearest));
    // The farthest geometry bounds the range, although the sky is visible: the range stays finite in depth.
    REQUIRE(report.backgroundVisible);
    REQUIRE(double(lightField.grid.focusRange->min) == Approx(lightField.grid.spacingX * fx / farthest));

    // capture.json records the ground-truth poses.
    std::ifstream stream(folder / "out" / "capture.json");
    const nlohmann::json json = nlohmann::json::parse(stream);
    REQUIRE(json["ground_truth"].size() == 2);
    REQUIRE(json["ground_truth"][1]["on_plane"] == false);
    REQUIRE(json["ground_truth"][1]["yaw_degrees"] == Approx(10.0));
    REQUIRE(json["spacing"][0] == Approx(report.spacing.horizontal));
    test::requireNoValidationErrors(context);
}
