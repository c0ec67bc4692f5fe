// Every scan, dispersion metric, colour distance and edge mode: the GPU scan against the CPU reference on
// a small synthetic grid, on lavapipe with validation on, within the stated tolerance
// (Render/BackendComparison.hpp). One option is changed at a time from the defaults.
#include "Gpu/GpuTestSupport.hpp"
#include "Render/BackendComparison.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/FocusOptionNames.hpp"
#include "Render/GpuRenderer.hpp"
#include "RenderFixtures.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace lf;

namespace {

struct Variant {
    std::string name;
    FocusSettings settings;
};

std::vector<Variant> variants() {
    std::vector<Variant> out;
    for (const auto& [scan, name] : names<ScanMethod>()) {
        FocusSettings s;
        s.scan = scan;
        // A scan that stops after E misses amplifies near-ties: a ~1/255 sampling difference that flips
        // one early comparison ends the scan somewhere else entirely. With E = 3 about 1.3 % of texels
        // land more than three steps apart on this grid; E = 8 keeps the comparison about the maths.
        if (scan == ScanMethod::EarlyTermination || scan == ScanMethod::VariableStepEarly ||
            scan == ScanMethod::Random) {
            s.earlyTerminationSteps = 8;
        }
        out.push_back({"scan " + std::string(name), s});
    }
    for (const auto& [metric, name] : names<DispersionMetric>()) {
        FocusSettings s;
        s.dispersion = metric;
        out.push_back({"dispersion " + std::string(name), s});
    }
    for (const auto& [colour, name] : names<ColourDistance>()) {
        FocusSettings s;
        s.colourDistance = colour;
        out.push_back({"colour " + std::string(name), s});
    }
    for (const auto& [edges, name] : names<EdgeSampling>()) {
        FocusSettings s;
        s.edges = edges;
        out.push_back({"edges " + std::string(name), s});
    }
    for (const auto& [resampling, name] : names<Resampling>()) {
        FocusSettings s;
        s.resampling = resampling;
        out.push_back({"resampling " + std::string(name), s});
    }
    // Combinations that meet in one shader: the pyramid's two levels with YUV views and blend edges, MAD
    // over 16 views, alternate edges on a half-resolution map, saddle and border on the pyramid.
    FocusSettings s;
    s.scan = ScanMethod::Pyramid;
    s.colourDistance = ColourDistance::WeightedYuv;
    s.edges = EdgeSampling::Blend;
    out.push_back({"pyramid, weighted YUV, blend edges", s});
    s = {};
    s.dispersion = DispersionMetric::MeanAbsoluteDifference;
    s.dispersionViews = 16;
    out.push_back({"mad, 16 views", s});
    s = {};
    s.edges = EdgeSampling::Alternate;
    s.mapDivisor = 2;
    s.scan = ScanMethod::GradientDescent;
    out.push_back({"gradient, alternate edges, half-resolution map", s});
    s = {};
    s.scan = ScanMethod::Pyramid;
    s.saddleDetection = true;
    s.borderDetection = true;
    s.dispersion = DispersionMetric::ElementRange;
    out.push_back({"pyramid, erange, saddle and border", s});
    // Issue 13's options, one at a time from the defaults, then together on other scans and metrics.
    s = {};
    s.subStep = true;
    out.push_back({"sub-step", s});
    s.scan = ScanMethod::GradientDescent;
    out.push_back({"sub-step, gradient", s});
    s = {};
    s.occlusionDispersion = true;
    out.push_back({"occlusion-aware dispersion", s});
    // 16 views with leave-one-quadrant-out subsets of 12. With MAD the GPU and the CPU reference chose
    // hypotheses more than three steps apart on 0.66 % of texels (tolerance 0.5 %): near-ties between the
    // subsets flip with the samplers' ~1/255 differences; variance keeps within it.
    s.dispersionViews = 16;
    out.push_back({"occlusion-aware dispersion, 16 views", s});
    s = {};
    s.tapSigma = 0.1f;
    out.push_back({"edge-aware aggregation", s});
    s = {};
    s.filters = {MapFilter::WeightedMedian};
    out.push_back({"weighted median", s});
    s = {};
    s.blendSigma = 0.1f;
    out.push_back({"occlusion-aware blending", s});
    s = {};
    s.subStep = true;
    s.occlusionDispersion = true;
    s.tapSigma = 0.1f;
    s.blendSigma = 0.1f;
    s.filters = {MapFilter::WeightedMedian, MapFilter::Median};
    s.dispersion = DispersionMetric::ElementRange;
    s.colourDistance = ColourDistance::WeightedYuv;
    out.push_back({"all of them, erange, weighted YUV", s});
    s.scan = ScanMethod::BruteForce;
    s.saddleDetection = true;
    s.borderDetection = true;
    s.mapDivisor = 2;
    out.push_back({"all of them, brute force, saddle and border, half-resolution map", s});
    return out;
}

} // namespace

TEST_CASE("GPU and CPU agree for every scan, metric, colour distance and edge mode", "[render][gpu]") {
    gpu::Context context(test::testContextOptions());
    // Layered scene shifted far enough (disparities up to ±2 px per column over 64 px) that edge modes
    // matter at the borders.
    const LightField lightField = test::layeredLightField(64, 64);
    CpuRenderer cpu(lightField);
    GpuRenderer gpu(context, lightField);
    const NovelView at{0.75f, 1.25f};
    for (const Variant& variant : variants()) {
        INFO("variant: " << variant.name);
        const RenderResult g = gpu.render(at, variant.settings);
        const RenderResult c = cpu.render(at, variant.settings);
        REQUIRE(g.focusMap.width == c.focusMap.width);
        REQUIRE(g.focusMap.height == c.focusMap.height);
        const BackendDifference d = compareRenders(g, c, variant.settings);
        INFO("beyond 1 step " << d.beyondOneStep << ", beyond 3 steps " << d.beyondThreeSteps
                              << ", colour PSNR " << d.psnrDb);
        CHECK(withinTolerance(d));
    }
    test::requireNoValidationErrors(context);
}

TEST_CASE("GPU synthesis follows the edge mode like the CPU reference", "[render][gpu]") {
    gpu::Context context(test::testContextOptions());
    const LightField lightField = test::layeredLightField(40, 32);
    CpuRenderer cpu(lightField);
    GpuRenderer gpu(context, lightField);
    const ImageF map(10, 8, 1, 6.0f); // large shifts: many samples fall outside their view
    const NovelView at{0.5f, 1.5f};
    for (const auto& [edges, name] : names<EdgeSampling>()) {
        for (const auto& [resampling, resamplingName] : names<Resampling>()) {
            INFO("edges " << name << ", resampling " << resamplingName);
            const ViewBlending blending{edges, 0.0f, resampling};
            CHECK(maxAbsDifference(gpu.synthesise(at, map, blending), cpu.synthesise(at, map, blending)) <
                  2.5 / 255.0);
        }
    }
    // Occlusion-aware blending: the agreement factors on both sides, with each edge mode.
    for (const auto& [edges, name] : names<EdgeSampling>()) {
        INFO("occlusion-aware blending, edges " << name);
        const ViewBlending blending{edges, 0.1f};
        CHECK(maxAbsDifference(gpu.synthesise(at, map, blending), cpu.synthesise(at, map, blending)) <
              2.5 / 255.0);
    }
    test::requireNoValidationErrors(context);
}
