// The focus-map filters: their defining properties on the CPU reference, and the GPU passes against it.
#include "Gpu/GpuTestSupport.hpp"
#include "Render/BackendComparison.hpp"
#include "Render/GpuRenderer.hpp"
#include "Render/MapFilters.hpp"
#include "RenderFixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace lf;

namespace {

// 0 left of column `edgeX`, 2 from it on: a depth edge as a focus map has one.
ImageF stepEdge(int width, int height, int edgeX) {
    ImageF map(width, height, 1);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            map.at(x, y) = x < edgeX ? 0.0f : 2.0f;
        }
    }
    return map;
}

// Irregular values (a hash, no ties) over a few depth layers, so every quadrant and pair choice matters.
ImageF irregularMap(int width, int height) {
    ImageF map(width, height, 1);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const unsigned h = (unsigned(x) * 73856093u) ^ (unsigned(y) * 19349663u);
            const float noise = float(h % 1000u) / 1000.0f;
            map.at(x, y) = (x + y < width ? -1.0f : 1.5f) + 0.4f * noise;
        }
    }
    return map;
}

// A guide whose colour changes at column `edgeX`: black left of it, white from it on (3 channels).
ImageF guideEdge(int width, int height, int edgeX) {
    ImageF guide(width, height, 3);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            for (int c = 0; c < 3; ++c) {
                guide.pixel(x, y)[c] = x < edgeX ? 0.0f : 1.0f;
            }
        }
    }
    return guide;
}

} // namespace

TEST_CASE("The weighted median moves a depth edge onto the guide's colour edge", "[render][filter]") {
    // The map's edge is a texel left of the colour edge (a block scan rounds depth edges like this): the
    // plain median keeps it where it is, the guided one moves it to the colour edge.
    const ImageF map = stepEdge(14, 9, 6);
    const ImageF guide = guideEdge(14, 9, 7);
    const ImageF guided = weightedMedianFilter(map, guide, 0.05f);
    CHECK(medianFilter3x3(map).data == map.data);
    CHECK(guided.data == stepEdge(14, 9, 7).data);
    // A guide of one colour weights every neighbour the same: a plain 5 x 5 median, which keeps the edge.
    CHECK(weightedMedianFilter(map, ImageF(14, 9, 3, 0.5f), 0.05f).data == map.data);
    // Without a guide, or with one of another size, it says what is missing.
    const std::vector<MapFilter> chain{MapFilter::WeightedMedian};
    CHECK_THROWS_WITH(applyMapFilters(map, chain), Catch::Contains("guide"));
    CHECK_THROWS_WITH(weightedMedianFilter(map, guideEdge(7, 9, 3), 0.05f), Catch::Contains("guide"));
}

TEST_CASE("Kuwahara and SNN keep a step edge sharp", "[render][filter]") {
    const ImageF edge = stepEdge(12, 9, 6);
    CHECK(kuwaharaFilter(edge).data == edge.data);
    CHECK(symmetricNearestNeighbourFilter(edge).data == edge.data);
    CHECK(medianFilter3x3(edge).data == edge.data);
}

TEST_CASE("SNN removes an isolated outlier; Kuwahara attenuates it and leaves its neighbours exact",
          "[render][filter]") {
    ImageF map(9, 9, 1, 1.0f);
    map.at(4, 4) = 9.0f;

    const ImageF snn = symmetricNearestNeighbourFilter(map);
    CHECK(snn.data == ImageF(9, 9, 1, 1.0f).data);

    // Every Kuwahara quadrant holds the centre texel, so the outlier is averaged into 9 texels (8 -> 8/9);
    // every other texel has a quadrant without it.
    const ImageF kuwahara = kuwaharaFilter(map);
    CHECK(kuwahara.at(4, 4) == Approx(1.0f + 8.0f / 9.0f));
    for (int y = 0; y < 9; ++y) {
        for (int x = 0; x < 9; ++x) {
            if (x != 4 || y != 4) {
                CHECK(kuwahara.at(x, y) == 1.0f);
            }
        }
    }
    // The chain applies in order: a median first removes it, then Kuwahara keeps the flat map.
    const std::vector<MapFilter> chain{MapFilter::Median, MapFilter::Kuwahara};
    CHECK(applyMapFilters(map, chain).data == ImageF(9, 9, 1, 1.0f).data);
    CHECK(applyMapFilters(map, {}).data == map.data);
}

TEST_CASE("GPU focus-map filters match the CPU reference", "[render][gpu][filter]") {
    gpu::Context context(test::testContextOptions());
    const LightField lightField = test::layeredLightField(16, 16);
    GpuRenderer gpu(context, lightField);
    const ImageF map = irregularMap(37, 29);

    std::vector<MapFilter> chain;
    SECTION("median") {
        chain = {MapFilter::Median};
    }
    SECTION("kuwahara") {
        chain = {MapFilter::Kuwahara};
    }
    SECTION("snn") {
        chain = {MapFilter::SymmetricNearestNeighbour};
    }
    SECTION("median, kuwahara, snn") {
        chain = {MapFilter::Median, MapFilter::Kuwahara, MapFilter::SymmetricNearestNeighbour};
    }
    SECTION("weighted median, median") {
        chain = {MapFilter::WeightedMedian, MapFilter::Median};
    }
    SECTION("none") {}
    INFO("filters: " << chain.size());
    // The guide the weighted median reads, stored as the GPU stores it (16-bit floats).
    ImageF guide(map.width, map.height, 3);
    for (int y = 0; y < map.height; ++y) {
        for (int x = 0; x < map.width; ++x) {
            const unsigned h = (unsigned(x) * 2654435761u) ^ (unsigned(y) * 40503u);
            for (int c = 0; c < 3; ++c) {
                guide.pixel(x, y)[c] = (x > y ? 0.6f : 0.2f) + 0.05f * float((h >> (8 * c)) % 100u) / 100.0f;
            }
        }
    }
    guide = halfPrecision(guide);
    const ImageF expected = applyMapFilters(map, chain, {&guide, 0.05f});
    const ImageF actual = gpu.filterMap(map, chain, &guide, 0.05f);
    REQUIRE(actual.width == expected.width);
    REQUIRE(actual.height == expected.height);
    // Same sums in the same order; only float contraction may differ.
    CHECK(maxAbsDifference(actual, expected) < 1e-5);
    test::requireNoValidationErrors(context);
}
