// The CPU reference's scan variants: every scan finds a plane's known disparity, the cheap scans cost
// fewer hypotheses than brute force, the edge modes sample as defined at the border, the metrics and the
// YUV conversion compute what docs/method.md says.
#include "Asset/SyntheticScene.hpp"
#include "Core/Metrics.hpp"
#include "Render/ColourSpace.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/CpuSampling.hpp"
#include "Render/Dispersion.hpp"
#include "Render/FocusOptionNames.hpp"
#include "Render/ScanKernel.hpp"
#include "RenderFixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace lf;

namespace {

// Fraction of interior texels (8 px margin, where no shifted sample leaves its view) within `tolerance`
// of `truth`, and the map's median.
struct MapAccuracy {
    double withinFraction = 0.0;
    float median = 0.0f;
};

MapAccuracy accuracy(const ImageF& map, float truth, float tolerance) {
    const int margin = 8;
    int within = 0;
    int total = 0;
    for (int y = margin; y < map.height - margin; ++y) {
        for (int x = margin; x < map.width - margin; ++x) {
            within += std::abs(map.at(x, y) - truth) <= tolerance ? 1 : 0;
            ++total;
        }
    }
    std::vector<float> values = map.data;
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
    return {double(within) / double(total), values[values.size() / 2]};
}

} // namespace

TEST_CASE("every scan finds the disparity of a textured plane", "[render][cpu][scan]") {
    const float truth = GENERATE(-1.25f, 0.75f);
    GridMetadata grid = test::smallGrid(3, 3, 64, 64);
    grid.focusRange = FocusRange{-2.0f, 2.0f};
    const LightField lightField = makeSyntheticLightField(planeScene(truth, 3), grid);
    CpuRenderer renderer(lightField);
    for (const auto& [scan, name] : names<ScanMethod>()) {
        FocusSettings settings;
        settings.scan = scan;
        settings.hypotheses = 33; // step 0.125: the truth is a hypothesis
        settings.filters.clear();
        settings.subStep = false; // each scan on the hypothesis grid; refinement has its own test below
        if (scan == ScanMethod::Random) {
            settings.earlyTerminationSteps = 16; // random order needs patience: 3 misses end it anywhere
        }
        const RenderResult result = renderer.render({1.25f, 0.75f}, settings);
        const MapAccuracy a = accuracy(result.focusMap, truth, 0.126f);
        INFO("scan " << name << ", truth " << truth << ": " << a.withinFraction * 100.0
                     << " % of texels within one step, median " << a.median);
        CHECK(a.median == Approx(truth).margin(1e-4));
        CHECK(a.withinFraction >= 0.95);
    }
}

TEST_CASE("early termination and the pyramid cost fewer hypotheses than brute force", "[render][cpu][scan]") {
    const LightField lightField = test::layeredLightField(64, 64);
    CpuRenderer renderer(lightField);
    FocusSettings settings;
    settings.scan = ScanMethod::BruteForce;
    const std::uint64_t texels = 64 * 64;
    const std::uint64_t brute = renderer.render({0.5f, 0.5f}, settings).costEvaluations;
    CHECK(brute == texels * std::uint64_t(settings.hypotheses));
    for (const ScanMethod scan :
         {ScanMethod::EarlyTermination, ScanMethod::VariableStep, ScanMethod::VariableStepEarly,
          ScanMethod::Random, ScanMethod::TopDown, ScanMethod::Hierarchical, ScanMethod::GradientDescent,
          ScanMethod::Pyramid}) {
        settings.scan = scan;
        const std::uint64_t visits = renderer.render({0.5f, 0.5f}, settings).costEvaluations;
        INFO("scan " << optionName(scan) << ": " << double(visits) / double(texels)
                     << " hypotheses per texel");
        CHECK(visits < brute);
        CHECK(visits > 0);
    }
    // Pyramid: N per coarse texel (a quarter of the texels) plus at most 2R + 1 per texel.
    settings.scan = ScanMethod::Pyramid;
    const std::uint64_t pyramid = renderer.render({0.5f, 0.5f}, settings).costEvaluations;
    CHECK(pyramid <= texels / 4 * 32 + texels * std::uint64_t(2 * settings.pyramidRefineSteps + 1));
    CHECK(pyramid > texels / 4 * 32);
}

TEST_CASE("the scans visit the hypotheses docs/method.md lists", "[render][scan]") {
    // A V-shaped cost with its minimum at `low`: every scan that finds it must report it.
    std::vector<int> visited;
    const int low = 21;
    auto cost = [&](int k) {
        visited.push_back(k);
        return float(std::abs(k - low));
    };
    shader::ScanConstants p{};
    p.hypotheses = 32;
    p.earlySteps = 3;
    p.gradientStarts = 4;
    using Visitor = shader::ScanVisitor<decltype(cost)>;

    SECTION("hierarchical: 5 coarse samples, then 4 per level with the step halved") {
        Visitor scan(cost, p);
        scan.scanHierarchical(32);
        CHECK(std::vector<int>(visited.begin(), visited.begin() + 5) == std::vector<int>{0, 7, 15, 23, 31});
        CHECK(scan.best() == low);
        CHECK(scan.visits() == 17);
    }
    SECTION("top-down: both ends, the middle, the quarters, then the midpoints next to the best") {
        Visitor scan(cost, p);
        scan.scanTopDown(32);
        CHECK(visited == std::vector<int>{0, 31, 16, 8, 24, 20, 28, 18, 22, 19, 21});
        CHECK(scan.best() == low);
    }
    SECTION("early termination stops earlySteps visits after the minimum") {
        Visitor scan(cost, p);
        CHECK(scan.scanHypotheses(LF_SCAN_EARLY, {0, 0}, 0) == low);
        CHECK(scan.visits() == low + 1 + 3);
    }
    SECTION("variable step grows over the slope's plateau-free descent only after misses") {
        // A falling curve improves at every visit, so the step stays 1 until the minimum.
        Visitor scan(cost, p);
        CHECK(scan.scanHypotheses(LF_SCAN_VARIABLE, {0, 0}, 0) == low);
        CHECK(std::vector<int>(visited.begin(), visited.begin() + 3) == std::vector<int>{0, 1, 2});
        CHECK(scan.visits() < 32);
    }
    SECTION("random: a permutation of distinct hypotheses") {
        p.earlySteps = 32;
        Visitor scan(cost, p);
        CHECK(scan.scanHypotheses(LF_SCAN_RANDOM, {5, 9}, 0) == low);
        CHECK(scan.visits() == 32);
        CHECK(std::set<int>(visited.begin(), visited.end()).size() == 32);
    }
    SECTION("gradient descent: branches from 4 evenly spaced starts reach the minimum") {
        Visitor scan(cost, p);
        CHECK(scan.scanHypotheses(LF_SCAN_GRADIENT, {0, 0}, 0) == low);
        CHECK(visited.front() == 3); // (2·0 + 1)·31 / 8
        CHECK(std::find(visited.begin(), visited.end(), 27) != visited.end());
        CHECK(scan.visits() < 32);
    }
    SECTION(
        "brute force visits every hypothesis in order; the pyramid's refinement 2R + 1 around its centre") {
        Visitor brute(cost, p);
        CHECK(brute.scanHypotheses(LF_SCAN_BRUTE, {0, 0}, 0) == low);
        CHECK(brute.visits() == 32);
        visited.clear();
        p.refineSteps = 2;
        Visitor refine(cost, p);
        CHECK(refine.scanHypotheses(LF_SCAN_PYRAMID_REFINE, {0, 0}, 19) == low);
        CHECK(visited == std::vector<int>{17, 18, 19, 20, 21});
    }
}

TEST_CASE("edge modes sample as defined outside the image", "[render][cpu][edges]") {
    // One row of four texels 0.1, 0.2, 0.3, 0.4 (in every channel); texel i's centre is at i + 0.5.
    std::vector<glm::vec3> texels;
    for (int i = 0; i < 4; ++i) {
        texels.emplace_back(0.1f * float(i + 1));
    }
    const CpuView row(4, 1, texels);
    auto at = [&](float x, EdgeSampling edges) {
        return row.sample(x, 0.5f, edges).x;
    };

    CHECK(at(-1.5f, EdgeSampling::Clamp) == Approx(0.1f));
    CHECK(at(5.5f, EdgeSampling::Clamp) == Approx(0.4f));
    CHECK(at(-1.5f, EdgeSampling::Blend) == Approx(0.1f)); // sampled like clamp; the scan drops it

    CHECK(at(-0.5f, EdgeSampling::Mirror) == Approx(0.1f));  // texel -1 mirrors to texel 0
    CHECK(at(-1.5f, EdgeSampling::Mirror) == Approx(0.2f));  // texel -2 to texel 1
    CHECK(at(5.5f, EdgeSampling::Mirror) == Approx(0.3f));   // texel 5 to texel 2
    CHECK(at(-1.0f, EdgeSampling::Mirror) == Approx(0.15f)); // bilinear between mirrored texels

    CHECK(at(-0.5f, EdgeSampling::Alternate) == Approx(0.2f)); // one beyond: the inner neighbour
    CHECK(at(-1.5f, EdgeSampling::Alternate) == Approx(0.1f)); // two beyond: the edge texel
    CHECK(at(-2.5f, EdgeSampling::Alternate) == Approx(0.2f));
    CHECK(at(4.5f, EdgeSampling::Alternate) == Approx(0.3f));
    CHECK(at(5.5f, EdgeSampling::Alternate) == Approx(0.4f));
    CHECK(at(1.5f, EdgeSampling::Alternate) == Approx(0.2f)); // inside: ordinary bilinear

    CHECK(alternateIndex(-3, 4) == 1);
    CHECK(alternateIndex(6, 4) == 2); // three beyond: the inner neighbour
    CHECK(alternateIndex(5, 4) == 3);
    CHECK(alternateIndex(2, 4) == 2);
    CHECK(insideImage({0.0f, 1.0f}, {4.0f, 1.0f}));
    CHECK(insideImage({4.0f, 0.5f}, {4.0f, 1.0f}));
    CHECK_FALSE(insideImage({-0.01f, 0.5f}, {4.0f, 1.0f}));
    CHECK_FALSE(insideImage({2.0f, 1.01f}, {4.0f, 1.0f}));
}

TEST_CASE("blend edges drop out-of-image views from the synthesis and renormalise", "[render][cpu][edges]") {
    // 2 x 2 grid of constant views; at (0.5, 0.5) with d = 8 the right column's samples of pixel 2 lie at
    // x = 2.5 - 4 < 0, so blend averages the left column only.
    GridMetadata grid = test::smallGrid(2, 2, 16, 16);
    LightField lightField;
    lightField.grid = grid;
    const std::uint8_t grey[4] = {40, 80, 120, 200};
    for (int v = 0; v < 4; ++v) {
        ImageRGBA8 image(16, 16);
        std::fill(image.rgba.begin(), image.rgba.end(), grey[v]);
        lightField.views.push_back(image);
    }
    CpuRenderer renderer(lightField);
    const ImageF map(1, 1, 1, 8.0f);
    const float clampValue = renderer.synthesise({0.5f, 0.5f}, map, {EdgeSampling::Clamp}).pixel(2, 8)[0];
    const float blendValue = renderer.synthesise({0.5f, 0.5f}, map, {EdgeSampling::Blend}).pixel(2, 8)[0];
    CHECK(clampValue == Approx((40 + 80 + 120 + 200) / 4.0 / 255.0));
    CHECK(blendValue == Approx((40 + 120) / 2.0 / 255.0)); // views (0, 0) and (0, 1)
}

TEST_CASE("dispersion metrics and colour distances compute their definitions", "[render][dispersion]") {
    const std::vector<glm::vec3> samples = {{0.2f, 0.5f, 0.1f}, {0.4f, 0.4f, 0.1f}, {0.3f, 0.8f, 0.2f}};
    const glm::vec3 rgb(1.0f);
    auto value = [&](DispersionMetric metric, const glm::vec3& weights) {
        Dispersion d(metric, weights);
        for (const glm::vec3& x : samples) {
            d.add(x);
        }
        return d.value();
    };
    // Element range: span (0.2, 0.4, 0.1), Chebyshev 0.4; Y only 0.2; weighted (0.25, 1, 1): 0.4.
    CHECK(value(DispersionMetric::ElementRange, rgb) == Approx(0.4f));
    CHECK(value(DispersionMetric::ElementRange, {1.0f, 0.0f, 0.0f}) == Approx(0.2f));
    // Total range: distances from the origin 0.5, 0.4, 0.8.
    CHECK(value(DispersionMetric::TotalRange, rgb) == Approx(0.4f));
    // Mean absolute difference: pairwise distances 0.2, 0.3, 0.4.
    CHECK(value(DispersionMetric::MeanAbsoluteDifference, rgb) == Approx(0.3f));
    // Variance: Welford's recurrence with the distance, checked against its two-pass form for n = 2.
    Dispersion two(DispersionMetric::Variance, rgb);
    two.add(samples[0]);
    two.add(samples[1]);
    CHECK(two.value() == Approx(2.0 * 0.1 * 0.1)); // distances to the mean 0.1 each, m2 / (n - 1)
    CHECK(value(DispersionMetric::Variance, rgb) > 0.0f);
    Dispersion one(DispersionMetric::MeanAbsoluteDifference, rgb);
    one.add(samples[0]);
    CHECK(one.value() == 0.0f);

    CHECK(distanceWeights(ColourDistance::WeightedYuv, 0.25f) == glm::vec3(0.25f, 1.0f, 1.0f));
    CHECK(distanceWeights(ColourDistance::LumaOnly, 0.25f) == glm::vec3(1.0f, 0.0f, 0.0f));
    CHECK_FALSE(usesYuv(ColourDistance::ChebyshevRgb));
    CHECK(usesYuv(ColourDistance::LumaOnly));
}

TEST_CASE("YUV conversion is BT.601 full range, once per view", "[render][colour]") {
    const glm::vec3 white = rgbToYuv({1.0f, 1.0f, 1.0f});
    CHECK(white.x == Approx(1.0f));
    CHECK(white.y == Approx(0.0f).margin(1e-6));
    CHECK(white.z == Approx(0.0f).margin(1e-6));
    const glm::vec3 red = rgbToYuv({1.0f, 0.0f, 0.0f});
    CHECK(red.x == Approx(0.299f));
    CHECK(red.y == Approx(-0.168736f));
    CHECK(red.z == Approx(0.5f));
    const glm::vec3 blue = rgbToYuv({0.0f, 0.0f, 1.0f});
    CHECK(blue.y == Approx(0.5f));
    CHECK(blue.z == Approx(-0.081312f));

    const CpuView rgb(2, 1, {glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1.0f)});
    const CpuView yuv = toYuv(rgb);
    CHECK(yuv.texel(0, 0).z == Approx(0.5f));
    CHECK(yuv.texel(1, 0).y == Approx(0.5f));
}

TEST_CASE("the pyramid's coarse level is the [1 3 3 1]/8 down-sampling", "[render][cpu][scan]") {
    std::vector<glm::vec3> texels;
    for (int i = 0; i < 6; ++i) {
        texels.emplace_back(float(i));
    }
    const CpuView coarse = downsampled(CpuView(6, 1, texels));
    REQUIRE(coarse.width() == 3);
    REQUIRE(coarse.height() == 1);
    CHECK(coarse.texel(0, 0).x == Approx((1 * 0 + 3 * 0 + 3 * 1 + 1 * 2) / 8.0)); // texel -1 clamps to 0
    CHECK(coarse.texel(1, 0).x == Approx((1 * 1 + 3 * 2 + 3 * 3 + 1 * 4) / 8.0));
    CHECK(coarse.texel(2, 0).x == Approx((1 * 3 + 3 * 4 + 3 * 5 + 1 * 5) / 8.0));
}

TEST_CASE("saddle and border detection need a scan with a whole cost curve", "[render][settings]") {
    FocusSettings settings;
    settings.saddleDetection = true;
    settings.scan = ScanMethod::GradientDescent;
    CHECK_THROWS_WITH(validate(settings), Catch::Contains("gradient"));
    settings.scan = ScanMethod::Pyramid;
    CHECK_NOTHROW(validate(settings));
    settings = {};
    settings.gradientStarts = 0;
    CHECK_THROWS_WITH(validate(settings), Catch::Contains("starts"));
}

TEST_CASE("sub-step refinement puts a plane between hypotheses at its disparity", "[render][cpu][substep]") {
    // Hypotheses 0.25 apart; the plane lies between two of them.
    const float truth = 0.37f;
    GridMetadata grid = test::smallGrid(3, 3, 64, 64);
    grid.focusRange = FocusRange{-1.0f, 1.0f};
    const LightField lightField = makeSyntheticLightField(planeScene(truth, 3), grid);
    CpuRenderer renderer(lightField);
    FocusSettings settings;
    settings.hypotheses = 9;
    settings.filters.clear();
    // The refinement alone: the default's edge-aware taps (tapSigma 0.1) weight fewer texels into each
    // block's cost on this flat-shaded texture, which makes the parabola noisier (80 % within, not 89 %).
    settings.tapSigma = 0.0f;
    // Within a quarter step: the quantised map never is (it is 0.12 or 0.13 px off); the parabola through a
    // bilinearly sampled variance is biased by a few hundredths of a pixel (8-bit views: 89 % within).
    const float quarterStep = 0.0625f;
    for (const ScanMethod scan : {ScanMethod::BruteForce, ScanMethod::Pyramid, ScanMethod::GradientDescent}) {
        settings.scan = scan;
        settings.subStep = false;
        const MapAccuracy quantised =
            accuracy(renderer.render({1.0f, 1.0f}, settings).focusMap, truth, quarterStep);
        settings.subStep = true;
        const MapAccuracy refined =
            accuracy(renderer.render({1.0f, 1.0f}, settings).focusMap, truth, quarterStep);
        INFO("scan " << optionName(scan) << ": median " << quantised.median << " on the hypothesis grid, "
                     << refined.median << " refined; within a quarter step "
                     << quantised.withinFraction * 100.0 << " % and " << refined.withinFraction * 100.0
                     << " %");
        CHECK(quantised.withinFraction == 0.0);
        CHECK(refined.median == Approx(truth).margin(0.03));
        CHECK(refined.withinFraction > 0.85);
    }
}
