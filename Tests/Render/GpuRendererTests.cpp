// The GPU passes against the CPU reference on small synthetic grids, on lavapipe with validation on.
// Tolerances: lavapipe filters 8-bit textures with fixed-point weights, so a sample can differ from the
// float reference by about 1/255; see each check for what that allows.
#include "Asset/SyntheticScene.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Render/BackendComparison.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/FocusRangeEstimate.hpp"
#include "Render/GpuRenderer.hpp"
#include "RenderFixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

using namespace lf;

TEST_CASE("GPU synthesis from a given focus map matches the CPU reference", "[render][gpu]") {
    gpu::Context context(test::testContextOptions());
    const LightField lightField = test::layeredLightField(40, 32);
    CpuRenderer cpu(lightField);
    GpuRenderer gpu(context, lightField);
    ImageF map(10, 8, 1);
    for (int y = 0; y < map.height; ++y) {
        for (int x = 0; x < map.width; ++x) {
            map.at(x, y) = -1.5f + 0.3f * float(x) + 0.1f * float(y);
        }
    }
    const NovelView at{1.3f, 0.6f};
    // One bilinear fetch per view: at most ~1/255 from lavapipe's fixed-point filter weights.
    CHECK(maxAbsDifference(gpu.synthesise(at, map), cpu.synthesise(at, map)) < 2.5 / 255.0);
    test::requireNoValidationErrors(context);
}

TEST_CASE("GPU block costs match the CPU reference", "[render][gpu]") {
    gpu::Context context(test::testContextOptions());
    const LightField lightField = test::layeredLightField(48, 40);
    CpuRenderer cpu(lightField);
    GpuRenderer gpu(context, lightField);
    const std::vector<float> disparities = wideScanDisparities(48, 40, 9);
    const std::vector<float> gpuCosts = gpu.blockCosts({0.5f, 1.5f}, disparities);
    const std::vector<float> cpuCosts = cpu.blockCosts({0.5f, 1.5f}, disparities);
    REQUIRE(gpuCosts.size() == cpuCosts.size());
    for (std::size_t i = 0; i < gpuCosts.size(); ++i) {
        CHECK(gpuCosts[i] == Approx(cpuCosts[i]).margin(2e-4).epsilon(0.02));
    }
    test::requireNoValidationErrors(context);
}

TEST_CASE("GPU and CPU renders agree for every option", "[render][gpu]") {
    gpu::Context context(test::testContextOptions());
    const LightField lightField = test::layeredLightField(48, 48);
    CpuRenderer cpu(lightField);
    GpuRenderer gpu(context, lightField);

    FocusSettings settings;
    std::string variant;
    SECTION("defaults") {
        variant = "defaults";
    }
    SECTION("single tap, no median") {
        variant = "single tap, no median";
        settings.block = BlockPattern::Single;
        settings.filters.clear();
    }
    SECTION("16 views, saddle and border") {
        variant = "16 views, saddle and border";
        settings.dispersionViews = 16;
        settings.saddleDetection = true;
        settings.borderDetection = true;
    }
    SECTION("half-resolution map, 2 median passes") {
        variant = "half-resolution map, 2 median passes";
        settings.mapDivisor = 2;
        settings.filters = {MapFilter::Median, MapFilter::Median};
    }
    SECTION("kuwahara and snn filters, depth of field") {
        variant = "kuwahara and snn filters, depth of field";
        // Brute force and clamp edges: Kuwahara turns a scan near-tie that flips between backends into a
        // different quadrant mean over its 5 x 5 window, so it is checked end to end on the scan with
        // the fewest flips; MapFilterTests.cpp checks the filters themselves on identical input maps.
        settings.scan = ScanMethod::BruteForce;
        settings.edges = EdgeSampling::Clamp;
        settings.filters = {MapFilter::Kuwahara, MapFilter::SymmetricNearestNeighbour};
        settings.depthOfField = {true, 0.5f, 0.25f, 3};
    }
    SECTION("automatic range") {
        variant = "automatic range";
        settings.autoRange = true;
    }
    SECTION("blend") {
        variant = "blend";
        settings.method = FocusMethod::Blend;
    }
    SECTION("global") {
        variant = "global";
        settings.method = FocusMethod::Global;
    }

    INFO("variant: " << variant);
    const NovelView at{0.75f, 1.25f};
    const RenderResult g = gpu.render(at, settings);
    const RenderResult c = cpu.render(at, settings);
    // The automatic range's block minima lie between the wide scan's steps (a parabola through block costs
    // that differ by sampling rounding), so the two ranges may differ by a little of their span: 1 %.
    const float rangeTolerance = 0.01f * (c.range.max - c.range.min);
    CHECK(g.range.min == Approx(c.range.min).margin(rangeTolerance));
    CHECK(g.range.max == Approx(c.range.max).margin(rangeTolerance));
    REQUIRE(g.focusMap.width == c.focusMap.width);
    REQUIRE(g.focusMap.height == c.focusMap.height);
    // Near-ties between hypotheses may flip with ~1/255 sampling differences. Stated tolerance (also in
    // docs/benchmarks.md; numbers in Render/BackendComparison.hpp): at most 3 % of texels more than one
    // hypothesis step apart, 0.5 % more than three, and the novel views within 50 dB of each other.
    const BackendDifference d = compareRenders(g, c, settings);
    INFO("beyond 1 step " << d.beyondOneStep << ", beyond 3 steps " << d.beyondThreeSteps << ", colour PSNR "
                          << d.psnrDb);
    CHECK(d.beyondOneStep <= kBackendTolerance.maxBeyondOneStep);
    CHECK(d.beyondThreeSteps <= kBackendTolerance.maxBeyondThreeSteps);
    CHECK(d.psnrDb > kBackendTolerance.minPsnrDb);
    test::requireNoValidationErrors(context);
}
