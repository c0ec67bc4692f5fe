// The CPU reference: geometry on exact synthetic content, the robustness steps by hand, the range.
#include "Asset/SyntheticScene.hpp"
#include "Core/Metrics.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/CpuSampling.hpp"
#include "Render/FocusRangeEstimate.hpp"
#include "Render/MapFilters.hpp"
#include "Render/ScanKernel.hpp"
#include "RenderFixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace lf;

TEST_CASE("a textured plane at known disparity is focused at that disparity everywhere", "[render][cpu]") {
    const float truth = GENERATE(-1.25f, 0.0f, 0.75f, 2.0f);
    GridMetadata grid = test::smallGrid(3, 3, 48, 40);
    grid.focusRange = FocusRange{-3.0f, 3.0f};
    const LightField lightField = makeSyntheticLightField(planeScene(truth, 3), grid);
    CpuRenderer renderer(lightField);
    FocusSettings settings;
    settings.hypotheses = 49; // step 0.125 px
    settings.filters.clear();
    settings.subStep = false; // the scan on the hypothesis grid (refinement: FocusVariantCpuTests)
    const NovelView at = GENERATE(NovelView{0.5f, 0.5f}, NovelView{1.25f, 0.75f}, NovelView{1.0f, 1.0f});
    const RenderResult result = renderer.render(at, settings);

    // Away from the borders (where shifted samples clamp) every texel is within one hypothesis step of the
    // truth (8-bit views cannot tell 0.125 px apart on a smooth texture everywhere), and the typical texel
    // is exactly at it.
    const int margin = 8;
    int wrong = 0;
    float worst = truth;
    for (int y = margin; y < grid.height - margin; ++y) {
        for (int x = margin; x < grid.width - margin; ++x) {
            const float chosen = result.focusMap.at(x, y);
            if (std::abs(chosen - truth) > 0.126f) {
                ++wrong;
                worst = std::abs(chosen - truth) > std::abs(worst - truth) ? chosen : worst;
            }
        }
    }
    INFO("truth " << truth << " at " << at.column << ", " << at.row << ": worst focus " << worst);
    CHECK(wrong == 0);
    std::vector<float> values = result.focusMap.data;
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
    CHECK(values[values.size() / 2] == Approx(truth).margin(1e-4));
    const ImageF expected = renderSyntheticView(planeScene(truth, 3), grid, at.column, at.row);
    CHECK(psnr(result.colour, expected) > 38.0);
}

TEST_CASE("the layered scene renders close to its ground truth between the input views", "[render][cpu]") {
    // 5 x 5 views, inputs every second view (disparities double to −2, 1 and 3 per input step); the target
    // is the real view at the centre of the first input cell.
    GridMetadata grid = test::smallGrid(5, 5, 64, 64);
    const SyntheticScene scene = layeredScene(64, 64);
    const LightField inputs = subGrid(makeSyntheticLightField(scene, grid), 2);
    CpuRenderer renderer(inputs);
    FocusSettings settings;
    const RenderResult perPixel = renderer.render({0.5f, 0.5f}, settings);
    settings.method = FocusMethod::Blend;
    const RenderResult blend = renderer.render({0.5f, 0.5f}, settings);
    const ImageF truth = renderSyntheticView(scene, grid, 1.0f, 1.0f);
    const double perPixelPsnr = psnr(perPixel.colour, truth);
    INFO("per-pixel " << perPixelPsnr << " dB, blend " << psnr(blend.colour, truth) << " dB");
    CHECK(perPixelPsnr > 30.0);
    CHECK(perPixelPsnr > psnr(blend.colour, truth) + 3.0);
}

TEST_CASE("the best single focus finds a plane's disparity", "[render][cpu]") {
    GridMetadata grid = test::smallGrid(2, 2, 48, 48);
    grid.focusRange = FocusRange{-2.0f, 2.0f};
    const LightField lightField = makeSyntheticLightField(planeScene(1.0f, 5), grid);
    CpuRenderer renderer(lightField);
    FocusSettings settings;
    settings.method = FocusMethod::Global;
    settings.hypotheses = 17; // step 0.25: 1.0 is a hypothesis
    const RenderResult result = renderer.render({0.5f, 0.5f}, settings);
    REQUIRE(result.focusMap.width == 1);
    CHECK(result.focusMap.at(0, 0) == Approx(1.0f));
}

TEST_CASE("the automatic range covers the scene's disparities and not much more", "[render][cpu]") {
    GridMetadata grid = test::smallGrid(3, 3, 96, 96);
    const LightField lightField = makeSyntheticLightField(layeredScene(96, 96), grid);
    CpuRenderer renderer(lightField);
    const FocusRange range = renderer.automaticRange();
    CHECK(range.min <= -1.0f);
    CHECK(range.max >= 1.5f);
    CHECK(range.min > -4.0f);
    CHECK(range.max < 4.0f);

    FocusSettings settings;
    settings.autoRange = true;
    const RenderResult result = renderer.render({1.5f, 0.5f}, settings);
    CHECK(result.range == range);
}

TEST_CASE("rows use the vertical ratio rho for non-square spacing", "[render][cpu]") {
    GridMetadata grid = test::smallGrid(3, 3, 48, 48);
    grid.spacingY = 2.0; // vertical shift per row = 2 d
    grid.focusRange = FocusRange{-2.0f, 2.0f};
    const LightField lightField = makeSyntheticLightField(planeScene(0.5f, 9), grid);
    CpuRenderer renderer(lightField);
    FocusSettings settings;
    settings.hypotheses = 17;
    settings.subStep = false; // 0.5 is a hypothesis: the grid scan must land on it exactly
    const RenderResult result = renderer.render({1.0f, 0.5f}, settings);
    CHECK(result.focusMap.at(24, 24) == Approx(0.5f));
}

namespace {
// The shaders' streaming choice (Shaders/include/cost_curve.h) over a stored curve.
int choose(const std::vector<float>& costs, bool saddle, bool border, float threshold = 0.05f,
           float tolerance = 0.05f) {
    const int n = int(costs.size());
    shader::CurveChoice curve = shader::curveBegin();
    for (const float value : costs) {
        shader::curveAdd(curve, value, n, saddle, 1.0f, 3);
    }
    return shader::curveFinish(curve, n, border, 3, threshold, tolerance);
}
} // namespace

TEST_CASE("saddle detection lets a steep local minimum beat a flat global one", "[render][curve]") {
    // Flat low plateau 0.30 at the start, a steep dip to 0.32 in the middle (lowered by 0.58 + 0.58).
    const std::vector<float> costs = {0.30f, 0.30f, 0.31f, 0.9f, 0.32f, 0.9f, 0.8f};
    CHECK(choose(costs, false, false) == 0);
    CHECK(choose(costs, true, false) == 4);
    // A dip lowered by less than its gap to the plateau does not win: 0.308 - (0.002 + 0.002) > 0.30.
    CHECK(choose({0.30f, 0.30f, 0.31f, 0.31f, 0.308f, 0.31f, 0.8f}, true, false) == 0);
}

TEST_CASE("saddle detection leaves a curve without strict interior minima alone", "[render][curve]") {
    CHECK(choose({0.1f, 0.2f, 0.3f, 0.4f}, true, false) == 0);
    CHECK(choose({0.4f, 0.3f, 0.2f, 0.1f}, true, false) == 3);
}

TEST_CASE("border detection picks a flat low tail at the far end", "[render][curve]") {
    // Thresholds relative to the curve's contrast (0.45 here: 0.5 - 0.05), 5 % each.
    // The tail's end 0.052 is not the minimum (0.05 is), but it ties with it and its tail is flat: it wins.
    CHECK(choose({0.5f, 0.2f, 0.1f, 0.05f, 0.051f, 0.052f}, false, false) == 3);
    CHECK(choose({0.5f, 0.2f, 0.1f, 0.05f, 0.051f, 0.052f}, false, true) == 5);
    // Not flat (a step of 0.03 > 0.05 x 0.48 in the tail): argmin.
    CHECK(choose({0.5f, 0.2f, 0.1f, 0.05f, 0.02f, 0.03f}, false, true) == 4);
    // A minimum that stands out of its curve (the end 0.07 above it, more than 0.05 x 0.48): argmin.
    CHECK(choose({0.5f, 0.2f, 0.1f, 0.02f, 0.09f, 0.09f}, false, true) == 3);
    // Units do not matter: the same curve ten times larger chooses the same.
    CHECK(choose({5.0f, 2.0f, 1.0f, 0.5f, 0.51f, 0.52f}, false, true) == 5);
    CHECK(choose({5.0f, 2.0f, 1.0f, 0.2f, 0.9f, 0.9f}, false, true) == 3);
    // The head: a flat low start wins the same way.
    CHECK(choose({0.052f, 0.051f, 0.05f, 0.1f, 0.2f, 0.5f}, false, true) == 0);
    // The defaults (1 %) still take a flat distant tail, and leave a tail that merely ties within 5 %.
    const FocusSettings d;
    CHECK(choose({0.5f, 0.2f, 0.1f, 0.05f, 0.0502f, 0.0504f}, false, true, d.borderThreshold,
                 d.borderTolerance) == 5);
    CHECK(choose({0.5f, 0.2f, 0.1f, 0.05f, 0.055f, 0.06f}, false, true) == 5);
    CHECK(choose({0.5f, 0.2f, 0.1f, 0.05f, 0.055f, 0.06f}, false, true, d.borderThreshold,
                 d.borderTolerance) == 3);
}

TEST_CASE("range from block costs trims outlier blocks, ignores end minima and widens by its span",
          "[render][range]") {
    const std::vector<float> disparities = {-4, -3, -2, -1, 0, 1, 2, 3, 4};
    std::vector<float> costs;
    auto addBlock = [&](int best) {
        for (int k = 0; k < 9; ++k) {
            costs.push_back(k == best ? 0.0f : 1.0f);
        }
    };
    for (int i = 0; i < 51; ++i) {
        addBlock(3 + i % 3); // minima at -1, 0, 1 (a symmetric curve: the vertex is the hypothesis)
    }
    addBlock(7); // one outlier at +3: the highest 2 % (one block of 52)
    addBlock(0); // a minimum at an end of the scan found none inside it: not counted
    const FocusRange range = rangeFromBlockCosts(costs, disparities);
    CHECK(range.min == Approx(-1.3f)); // -1 widened by 15 % of the span 2
    CHECK(range.max == Approx(1.3f));  // +1 widened; the +3 outlier is trimmed
    // Without trimming the outlier counts.
    CHECK(rangeFromBlockCosts(costs, disparities, {0.0f, 0.15f}).max == Approx(3.6f));

    // A block's minimum lies between the hypotheses: the parabola's vertex (costs 1, 0, 0.5 around 0:
    // 1/6 towards the lower neighbour). One block: no span, so the range reaches the next steps outward.
    const std::vector<float> one = {2, 2, 2, 1, 0, 0.5f, 2, 2, 2};
    const FocusRange single = rangeFromBlockCosts(one, disparities, {0.0f, 0.5f});
    CHECK(single.min == Approx(0.0f));
    CHECK(single.max == Approx(1.0f));
    const std::vector<float> two = {2, 2, 2, 1, 0, 0.5f, 2, 2, 2, 2, 2, 2, 2, 2, 1, 0, 1, 2};
    const FocusRange pair = rangeFromBlockCosts(two, disparities, {0.0f, 0.0f});
    CHECK(pair.min == Approx(1.0f / 6.0f));
    CHECK(pair.max == Approx(2.0f));
}

TEST_CASE("median filter removes isolated focus errors", "[render][filter]") {
    ImageF map(5, 5, 1, 1.0f);
    map.at(2, 2) = 9.0f;
    const ImageF filtered = medianFilter3x3(map);
    CHECK(filtered.at(2, 2) == 1.0f);
}

TEST_CASE("bad settings name the field", "[render][settings]") {
    const LightField lightField = test::layeredLightField(16, 16);
    CpuRenderer renderer(lightField);
    FocusSettings settings;
    settings.hypotheses = 1;
    CHECK_THROWS_WITH(renderer.render({0.5f, 0.5f}, settings), Catch::Contains("hypotheses"));
    settings = {};
    settings.mapDivisor = 3;
    CHECK_THROWS_WITH(renderer.render({0.5f, 0.5f}, settings), Catch::Contains("divisor"));
    settings = {};
    settings.range = FocusRange{1.0f, -1.0f};
    CHECK_THROWS_WITH(renderer.render({0.5f, 0.5f}, settings), Catch::Contains("min < max"));
}

TEST_CASE("Catmull-Rom resampling reproduces texels and ramps and keeps detail", "[render][sampling]") {
    // Weights: they sum to 1 and give the texel itself at t = 0.
    for (const float t : {0.0f, 0.25f, 0.5f, 0.9f}) {
        const glm::vec4 w = shader::catmullRomWeights(t);
        CHECK(w.x + w.y + w.z + w.w == Approx(1.0f));
    }
    CHECK(shader::catmullRomWeights(0.0f) == glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));

    // A horizontal ramp: read exactly between texel centres away from the edges (a cubic reproduces it).
    std::vector<glm::vec3> ramp;
    std::vector<glm::vec3> stripes;
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            ramp.emplace_back(float(x) / 8.0f);
            stripes.emplace_back(x % 2 == 0 ? 0.0f : 1.0f);
        }
    }
    const CpuView rampView(8, 8, ramp);
    for (const EdgeSampling edges : {EdgeSampling::Clamp, EdgeSampling::Mirror, EdgeSampling::Alternate}) {
        CHECK(rampView.sampleCubic(3.7f, 4.2f, edges).x == Approx(3.2f / 8.0f));
        CHECK(rampView.sampleCubic(2.5f, 4.5f, edges).x == Approx(rampView.texel(2, 4).x));
    }
    // At the edge texel's centre the footprint reaches past the edge (clamped) and still gives the texel.
    CHECK(rampView.sampleCubic(0.5f, 4.5f, EdgeSampling::Clamp).x == Approx(0.0f).margin(1e-6));
    CHECK(rampView.sampleCubic(7.5f, 4.5f, EdgeSampling::Clamp).x == Approx(7.0f / 8.0f));

    // Alternating columns a quarter texel off their centres: the linear filter mixes them 3:1, the cubic
    // keeps more of the contrast.
    const CpuView stripeView(8, 8, stripes);
    const float linear = stripeView.sample(3.75f, 4.5f).x; // between column 3 (1) and 4 (0)
    const float cubic = stripeView.sampleCubic(3.75f, 4.5f, EdgeSampling::Clamp).x;
    CHECK(linear == Approx(0.75f));
    CHECK(cubic > 0.8f);
}
