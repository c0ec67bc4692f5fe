#include "Asset/SyntheticScene.hpp"
#include "Core/Error.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lf;
using test::smallGrid;

TEST_CASE("Synthetic: views at integer positions equal the exact render within quantisation",
          "[asset][synthetic]") {
    const GridMetadata grid = smallGrid(5, 4, 48, 40);
    const SyntheticScene scene = layeredScene(48, 40);
    const LightField lightField = makeSyntheticLightField(scene, grid);
    REQUIRE(lightField.views.size() == 20);
    REQUIRE(lightField.grid.focusRange);
    CHECK(lightField.grid.focusRange == FocusRange{-1.0f, 1.5f});
    for (int row = 0; row < grid.rows; ++row) {
        for (int column = 0; column < grid.columns; ++column) {
            const ImageF exact = renderSyntheticView(scene, grid, float(column), float(row));
            const ImageF stored = toFloat(lightField.view(column, row));
            double worst = 0.0;
            for (std::size_t i = 0; i < exact.data.size(); ++i) {
                worst = std::max(worst, std::abs(double(exact.data[i]) - double(stored.data[i])));
            }
            CHECK(worst <= 0.5 / 255.0 + 1e-6);
        }
    }
}

TEST_CASE("Synthetic: a plane's view (c, r) is the centre view shifted by d·(c − c*, r − r*)",
          "[asset][synthetic]") {
    for (int d : {-2, 1, 3}) {
        INFO("d = " << d);
        const GridMetadata grid = smallGrid(5, 5, 40, 32);
        const LightField lightField = makeSyntheticLightField(planeScene(float(d), 11), grid);
        const ImageRGBA8& centre = lightField.view(2, 2);
        for (int row = 0; row < 5; ++row) {
            for (int column = 0; column < 5; ++column) {
                const int shiftX = d * (column - 2), shiftY = d * (row - 2);
                const ImageRGBA8& view = lightField.view(column, row);
                int mismatches = 0;
                for (int y = 0; y < grid.height; ++y) {
                    for (int x = 0; x < grid.width; ++x) {
                        const int sx = x + shiftX, sy = y + shiftY;
                        if (sx < 0 || sy < 0 || sx >= grid.width || sy >= grid.height) {
                            continue;
                        }
                        mismatches +=
                            std::equal(view.pixel(x, y), view.pixel(x, y) + 4, centre.pixel(sx, sy)) ? 0 : 1;
                    }
                }
                CHECK(mismatches == 0);
            }
        }
    }
}

TEST_CASE("Synthetic: row shifts scale with ρ = Δy/Δx; continuous positions shift exactly",
          "[asset][synthetic]") {
    GridMetadata grid = smallGrid(3, 3, 32, 32);
    grid.spacingY = 2.0 * grid.spacingX;
    const SyntheticScene scene = planeScene(1.0f, 5);
    const ImageF centre = renderSyntheticView(scene, grid, 1.0f, 1.0f);
    const ImageF below = renderSyntheticView(scene, grid, 1.0f, 2.0f);     // shows centre at y + 2
    const ImageF halfRight = renderSyntheticView(scene, grid, 2.5f, 1.0f); // shows centre at x + 1.5 ...
    const ImageF right = renderSyntheticView(scene, grid, 2.0f, 1.0f);     // ... and x + 1
    for (int y = 0; y < 28; ++y) {
        for (int x = 0; x < 28; ++x) {
            CHECK(below.at(x, y, 1) == centre.at(x, y + 2, 1));
            CHECK(right.at(x, y, 0) == centre.at(x + 1, y, 0));
        }
    }
    CHECK(halfRight.at(3, 3, 0) != right.at(3, 3, 0)); // a genuinely new position, not a copy
}

TEST_CASE("Synthetic: nearer layers occlude and the disparity map is exact", "[asset][synthetic]") {
    const GridMetadata grid = smallGrid(3, 3, 64, 64);
    const SyntheticScene scene = layeredScene(64, 64);
    const ImageF disparity = syntheticDisparity(scene, grid, 1.0f, 1.0f);
    REQUIRE(disparity.channels == 1);
    CHECK(disparity.at(2, 2) == -1.0f);  // background
    CHECK(disparity.at(15, 15) == 0.5f); // first rectangle only
    CHECK(disparity.at(33, 33) == 1.5f); // where the rectangles overlap, the nearer wins
    CHECK(disparity.at(50, 48) == 1.5f);
    // From the view one column to the right the d = 1.5 rectangle moves 1.5 px left: its left edge
    // (x0 = 28.8 in the centre view) is at 27.3, so pixel centre 27.5 is covered, 26.5 is not.
    const ImageF right = syntheticDisparity(scene, grid, 2.0f, 1.0f);
    CHECK(right.at(27, 50) == 1.5f);
    CHECK(right.at(26, 50) == -1.0f);
    // The colour follows the winning layer's texture at the shifted point.
    const ImageF colour = renderSyntheticView(scene, grid, 2.0f, 1.0f);
    const auto expected = scene.layers[2].texture.colourAt(27.5 + 1.5, 50.5);
    CHECK(colour.at(27, 50, 0) == expected[0]);
    CHECK(colour.at(27, 50, 3) == 1.0f);

    SyntheticScene holes;
    holes.layers.push_back({0.0f, LayerRect{0, 0, 8, 8}, randomTexture(3)});
    const ImageF uncovered = syntheticDisparity(holes, smallGrid(2, 2, 16, 16), 0.5f, 0.5f);
    CHECK(std::isnan(uncovered.at(12, 12)));
    CHECK(renderSyntheticView(holes, smallGrid(2, 2, 16, 16), 0.5f, 0.5f).at(12, 12, 0) == 0.0f);
}

TEST_CASE("Synthetic: textures are seeded, band-limited and inside [0, 1]", "[asset][synthetic]") {
    const SyntheticTexture a = randomTexture(42), b = randomTexture(42), c = randomTexture(43);
    CHECK(a.colourAt(3.5, 7.5) == b.colourAt(3.5, 7.5));
    CHECK(a.colourAt(3.5, 7.5) != c.colourAt(3.5, 7.5));
    for (const TextureWave& wave : a.waves) {
        CHECK(std::hypot(wave.frequencyX, wave.frequencyY) <= 0.25 + 1e-12);
    }
    for (int i = 0; i < 1000; ++i) {
        for (float v : a.colourAt(i * 0.7, i * 1.3)) {
            CHECK((v >= 0.05f && v <= 0.95f));
        }
    }
    CHECK_THROWS_AS(randomTexture(1, 4, 1.0), Error);
    CHECK_THROWS_AS(makeSyntheticLightField(planeScene(0.0f), smallGrid(0, 2, 8, 8)), Error);
}
