// makeQuilt, the pipeline behind `lightfield quilt`: views, zero-parallax plane, depth-of-field pre-filter,
// quilt and panel, on small synthetic light fields with the CPU renderer and the CPU interleave.
#include "Display/Interleave.hpp"
#include "Display/QuiltMaker.hpp"
#include "DisplayFixtures.hpp"
#include "Render/CpuRenderer.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lf;
using namespace lf::display;

namespace {

LightField dominantPlaneField() {
    GridMetadata grid = test::smallGrid(5, 3, 64, 48);
    grid.focusRange = FocusRange{-2.0f, 2.0f};
    return makeSyntheticLightField(test::dominantPlaneScene(64, 48, 1.0f, -1.5f, 2.0f), grid);
}

// Mean absolute difference between horizontally neighbouring pixels over a rectangle of a tile: high for
// sharp texture, low after a blur.
double sharpness(const ImageRGBA8& tile, int x0, int y0, int x1, int y1) {
    double sum = 0.0;
    int count = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x + 1 < x1; ++x)
            for (int c = 0; c < 3; ++c, ++count)
                sum += std::abs(int(tile.pixel(x + 1, y)[c]) - int(tile.pixel(x, y)[c]));
    return sum / count;
}

} // namespace

TEST_CASE("makeQuilt chooses the plane, reports every method and interleaves the result",
          "[display][quilt]") {
    const LightField lightField = dominantPlaneField();
    CpuRenderer renderer(lightField);
    QuiltRequest request;
    request.layout = layoutForTiles(3, 2, 64, 48);
    request.autofocus = {AutofocusMethod::Ghost, AutofocusMethod::EdgeEnergy};
    request.autofocusHypotheses = 17;
    request.calibration = test::smallCalibration(96, 72);
    request.dog = {3, 0.0f, 3.0f};
    request.interleaveResult = true;
    const QuiltProduct product = makeQuilt(renderer, lightField.grid, request);
    REQUIRE(product.autofocus.size() == 2);
    CHECK(product.autofocus[0].first == AutofocusMethod::Ghost);
    CHECK(product.zeroParallax == product.autofocus[0].second.choice.focus);
    CHECK(std::abs(product.zeroParallax - 1.0f) <= 0.25f);
    CHECK(product.quilt.width == 192);
    CHECK(product.quilt.height == 96);
    REQUIRE(product.panel);
    CHECK(product.panel->rgba == interleave(product.quilt, request.layout, *request.calibration).rgba);
    CHECK(product.ghostPixelsPerDisparity > 0.0f);
    CHECK(product.renderMs > 0.0);

    // A given plane is used as it is, and no autofocus runs.
    QuiltRequest fixed = request;
    fixed.zeroParallax = -1.5f;
    fixed.interleaveResult = false;
    const QuiltProduct given = makeQuilt(renderer, lightField.grid, fixed);
    CHECK(given.zeroParallax == -1.5f);
    CHECK(given.autofocus.empty());
    CHECK_FALSE(given.panel);
}

TEST_CASE("the depth-of-field pre-filter blurs what lies off the zero-parallax plane", "[display][quilt]") {
    // The plane (d = 1) on the left half, the background (d = -1.5, 2.5 px off it) on the right.
    SyntheticScene scene = test::dominantPlaneScene(64, 48, 1.0f, -1.5f, 2.0f);
    scene.layers[1].rect = LayerRect{-16.0, -16.0, 32.0, 64.0};
    scene.layers.pop_back();
    GridMetadata grid = test::smallGrid(5, 3, 64, 48);
    grid.focusRange = FocusRange{-2.0f, 2.0f};
    const LightField lightField = makeSyntheticLightField(scene, grid);
    CpuRenderer renderer(lightField);
    QuiltRequest request;
    request.layout = layoutForTiles(2, 1, 64, 48);
    request.zeroParallax = 1.0f;
    const QuiltProduct sharp = makeQuilt(renderer, lightField.grid, request);
    request.depthOfField = true;
    request.depthOfFieldTaps = 4;
    const QuiltProduct blurred = makeQuilt(renderer, lightField.grid, request);
    REQUIRE(blurred.depthOfFieldPoint);
    CHECK(std::abs(blurred.depthOfFieldPoint->disparity - 1.0f) < 0.5f);
    const ImageRGBA8 a = extractTile(sharp.quilt, request.layout, 0);
    const ImageRGBA8 b = extractTile(blurred.quilt, request.layout, 0);
    // The background, away from the plane's edge by more than the blur's reach, loses its detail; the
    // plane keeps it.
    const double backgroundBefore = sharpness(a, 48, 4, 60, 44),
                 backgroundAfter = sharpness(b, 48, 4, 60, 44);
    const double planeBefore = sharpness(a, 4, 4, 22, 44), planeAfter = sharpness(b, 4, 4, 22, 44);
    INFO("background " << backgroundBefore << " -> " << backgroundAfter << ", plane " << planeBefore << " -> "
                       << planeAfter);
    CHECK(backgroundAfter < 0.7 * backgroundBefore);
    CHECK(planeAfter > 0.9 * planeBefore);
}

TEST_CASE("makeQuilt refuses what it cannot do, naming it", "[display][quilt]") {
    const LightField lightField = dominantPlaneField();
    CpuRenderer renderer(lightField);
    QuiltRequest request;
    request.layout = layoutForTiles(2, 1, 16, 12);
    request.autofocus = {AutofocusMethod::EdgeEnergy};
    CHECK_THROWS_WITH(makeQuilt(renderer, lightField.grid, request), Catch::Contains("needs a calibration"));
    request.autofocus.clear();
    CHECK_THROWS_WITH(makeQuilt(renderer, lightField.grid, request),
                      Catch::Contains("no zero-parallax plane"));
    request.zeroParallax = 0.0f;
    request.interleaveResult = true;
    CHECK_THROWS_WITH(makeQuilt(renderer, lightField.grid, request),
                      Catch::Contains("interleaved image needs a calibration"));
}
