// The display camera model (DESIGN §7): views along a row, leftmost first, tan spacing over the cone, and
// the zero-parallax shift that keeps one disparity still in every view.
#include "Asset/SyntheticScene.hpp"
#include "Display/DisplayCamera.hpp"
#include "Display/DisplayRig.hpp"
#include "Display/DisplayViews.hpp"
#include "Display/QuiltCompose.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace lf;
using namespace lf::display;

TEST_CASE("display views run left to right across the grid with the cone's tan spacing",
          "[display][camera]") {
    const GridMetadata grid = test::smallGrid(9, 5, 64, 48);
    DisplayCameraSettings settings;
    settings.viewConeDegrees = 40.0;
    const std::vector<DisplayView> views = displayViews(grid, 45, settings);
    REQUIRE(views.size() == 45);
    CHECK(views.front().at.column == Approx(0.0f).margin(1e-5)); // view 0 is the leftmost
    CHECK(views.back().at.column == Approx(8.0f).margin(1e-5));
    CHECK(views[22].at.column == 4.0f); // the middle view is on the centre column
    for (const DisplayView& view : views)
        CHECK(view.at.row == 2.0f);
    for (std::size_t i = 1; i < views.size(); ++i)
        CHECK(views[i].columnOffset > views[i - 1].columnOffset);
    // tan(a) spacing: wider steps towards the edges of the cone, symmetric about the centre.
    const float centreStep = views[23].columnOffset - views[22].columnOffset;
    const float edgeStep = views[44].columnOffset - views[43].columnOffset;
    CHECK(edgeStep > 1.1f * centreStep);
    CHECK(views[10].columnOffset == Approx(-views[34].columnOffset));
    // The offset of view i is tan(a_i) / tan(cone/2) of the half baseline.
    const double a5 = (5.0 / 44.0 - 0.5) * 40.0 * std::numbers::pi / 180.0;
    CHECK(views[5].columnOffset == Approx(std::tan(a5) / std::tan(20.0 * std::numbers::pi / 180.0) * 4.0));

    settings.baseline = 0.5f;
    settings.row = 1.0f;
    const std::vector<DisplayView> half = displayViews(grid, 45, settings);
    CHECK(half.front().at.column == Approx(2.0f));
    CHECK(half.back().at.column == Approx(6.0f));
    CHECK(half.front().at.row == 1.0f);

    settings.baseline = 0.0f;
    CHECK_THROWS_WITH(displayViews(grid, 45, settings), Catch::Contains("baseline"));
    settings.baseline = 1.0f;
    settings.row = 7.0f;
    CHECK_THROWS_WITH(displayViews(grid, 45, settings), Catch::Contains("row 7"));
}

TEST_CASE("the zero-parallax shift keeps points of that disparity still in every tile", "[display][camera]") {
    // Exact synthetic views of a textured plane at disparity 1.25: with the zero-parallax plane there every
    // tile shows the same picture (the sheared frusta's common window), away from the borders the shift
    // uncovers; with the plane elsewhere the tiles differ.
    const float plane = 1.25f;
    const GridMetadata grid = test::smallGrid(5, 2, 48, 32);
    // Long periods (16..48 px), so resampling at sub-pixel shifts changes a texel by at most a few levels.
    SyntheticScene scene;
    scene.layers.push_back(SyntheticLayer{plane, std::nullopt, randomTexture(5, 4, 16.0, 48.0)});
    DisplayViewSet set;
    set.views = displayViews(grid, 8, DisplayCameraSettings{});
    for (const DisplayView& view : set.views)
        set.images.push_back(toRGBA8(renderSyntheticView(scene, grid, view.at.column, view.at.row)));
    const QuiltLayout layout = layoutForTiles(4, 2, 48, 32);

    auto maxTileDifference = [&](float zeroParallax) {
        const ImageRGBA8 quilt = quiltAt(set, layout, TileFit::Letterbox, zeroParallax);
        const ImageRGBA8 first = extractTile(quilt, layout, 0);
        int worst = 0;
        for (int i = 1; i < layout.viewCount(); ++i) {
            const ImageRGBA8 tile = extractTile(quilt, layout, i);
            for (int y = 0; y < 32; ++y)
                for (int x = 8; x < 40; ++x) // the largest shift is 1.25 * 2 = 2.5 px; keep clear of it
                    for (int c = 0; c < 3; ++c)
                        worst =
                            std::max(worst, std::abs(int(tile.pixel(x, y)[c]) - int(first.pixel(x, y)[c])));
        }
        return worst;
    };
    CHECK(maxTileDifference(plane) <= 3); // 8-bit views resampled at sub-pixel shifts
    CHECK(maxTileDifference(0.0f) > 20);
    CHECK(maxTileDifference(-plane) > 20);
}

TEST_CASE("views of another aspect are letterboxed or cropped into the tiles", "[display][camera]") {
    // A 2:1 view of a left-dark, right-bright ramp into square tiles.
    ImageRGBA8 view(64, 32);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c)
                view.pixel(x, y)[c] = std::uint8_t(x * 4);
    QuiltLayout layout = layoutForTiles(1, 1, 32, 32);
    const ImageRGBA8 boxed = viewToTile(view, 0.0f, layout, TileFit::Letterbox);
    CHECK(int(boxed.pixel(16, 2)[0]) == 0);   // a bar above
    CHECK(int(boxed.pixel(16, 29)[0]) == 0);  // and below
    CHECK(int(boxed.pixel(31, 16)[0]) > 240); // the whole width is there: the right edge is bright
    CHECK(int(boxed.pixel(0, 16)[0]) < 8);
    const ImageRGBA8 cropped = viewToTile(view, 0.0f, layout, TileFit::Crop);
    CHECK(int(cropped.pixel(16, 2)[0]) > 100); // no bars
    CHECK(int(cropped.pixel(0, 16)[0]) > 50);  // the left quarter is cut away
    CHECK(int(cropped.pixel(31, 16)[0]) < 200);
    CHECK(tilePixelsPerViewPixel(layout, 64, 32, TileFit::Letterbox) == Approx(0.5f));
    CHECK(tilePixelsPerViewPixel(layout, 64, 32, TileFit::Crop) == Approx(1.0f));
}

TEST_CASE("a display rig keeps the zero-parallax plane still and moves nearer points left",
          "[display][camera]") {
    // A host camera at (1, 2, 5) looking down -Z, the plane 3 m ahead, a 40 degree cone, 9 cameras.
    glm::mat4 host(1.0f);
    host[3] = glm::vec4(1.0f, 2.0f, 5.0f, 1.0f);
    const float focus = 3.0f;
    const std::vector<RigCamera> rig = displayRig(host, focus, 40.0, 9);
    REQUIRE(rig.size() == 9);
    CHECK(rig[4].offset == 0.0f);
    CHECK(rig[0].offset == Approx(-3.0 * std::tan(20.0 * std::numbers::pi / 180.0)));
    CHECK(rig[8].offset == Approx(-rig[0].offset));
    CHECK(rig[0].cameraToWorld[3].x == Approx(1.0f + rig[0].offset));
    CHECK(rig[0].cameraToWorld[3].y == 2.0f);

    // Vulkan-style perspective, 60 degrees vertical, aspect 1.5.
    const float t = std::tan(0.5f);
    glm::mat4 projection(0.0f);
    projection[0][0] = 1.0f / (1.5f * t);
    projection[1][1] = -1.0f / t;
    projection[2][2] = -1.0f;
    projection[2][3] = -1.0f;
    projection[3][2] = -0.1f;
    auto ndcX = [&](const RigCamera& camera, glm::vec3 world) {
        const glm::mat4 clip =
            shearedProjection(projection, camera.offset, focus) * glm::inverse(camera.cameraToWorld);
        const glm::vec4 p = clip * glm::vec4(world, 1.0f);
        return p.x / p.w;
    };
    const glm::vec3 onPlane(1.4f, 2.3f, 2.0f); // 3 m in front of the host camera
    const glm::vec3 nearer(1.4f, 2.3f, 3.5f);  // 1.5 m in front
    const glm::vec3 farther(1.4f, 2.3f, -1.0f);
    for (const RigCamera& camera : rig)
        CHECK(ndcX(camera, onPlane) == Approx(ndcX(rig[4], onPlane)).margin(1e-5));
    for (std::size_t i = 1; i < rig.size(); ++i) {
        CHECK(ndcX(rig[i], nearer) < ndcX(rig[i - 1], nearer)); // camera right: near points move left
        CHECK(ndcX(rig[i], farther) > ndcX(rig[i - 1], farther));
    }
    CHECK_THROWS_WITH(displayRig(host, 0.0f, 40.0, 9), Catch::Contains("distance must be positive"));
    CHECK_THROWS_WITH(displayRig(host, 3.0f, 40.0, 101), Catch::Contains("1..100 cameras"));
}
