// The stride-k protocol: which targets, where they are rendered, in which units, and that the CPU
// reference reaches the quality the method promises on a scene with exact ground truth.
#include "Asset/SyntheticScene.hpp"
#include "Core/Error.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/Evaluation.hpp"

#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

GridMetadata squareGrid(int side, int size) {
    return test::smallGrid(side, side, size, size);
}

// What the protocol asked a renderer for; outlives the renderer, which the protocol destroys.
struct Requests {
    std::vector<NovelView> positions;
    FocusSettings lastSettings;
};

// Records the requests and answers with a grey image.
class RecordingRenderer final : public Renderer {
public:
    RecordingRenderer(const GridMetadata& grid, Requests& requests) : grid_(grid), requests_(requests) {}
    RenderResult render(const NovelView& view, const FocusSettings& settings) override {
        requests_.positions.push_back(view);
        requests_.lastSettings = settings;
        RenderResult result;
        result.colour = ImageF(grid_.width, grid_.height, 4, 0.5f);
        result.focusMap = ImageF(1, 1, 1);
        result.timings.focusMs = double(requests_.positions.size()); // 1, 2, 3, ...: the median is checkable
        return result;
    }

private:
    GridMetadata grid_;
    Requests& requests_;
};

} // namespace

TEST_CASE("Evaluation: targets are the cell centres between the inputs", "[render][evaluation]") {
    const GridMetadata nine = squareGrid(9, 16);
    CHECK(strideTargets(nine, 2).size() == 16);
    CHECK(strideTargets(nine, 4) == std::vector<EvaluationTarget>{{2, 2}, {6, 2}, {2, 6}, {6, 6}});
    CHECK(strideTargets(nine, 8) == std::vector<EvaluationTarget>{{4, 4}});
    // 17 x 17 at stride 8: inputs 0, 8, 16, targets 4 and 12.
    CHECK(strideTargets(squareGrid(17, 16), 8).size() == 4);
    // A grid whose last column is not an input: targets stay inside cells of inputs.
    GridMetadata wide = squareGrid(6, 16);
    wide.columns = 7;
    CHECK(strideTargets(wide, 4) == std::vector<EvaluationTarget>{{2, 2}});

    CHECK_THROWS_WITH(strideTargets(nine, 1), Contains("at least 2"));
    CHECK_THROWS_WITH(strideTargets(nine, 0), Contains("at least 2"));
    CHECK_THROWS_WITH(strideTargets(nine, 9), Contains("fewer than 2 x 2"));
}

TEST_CASE("Evaluation: targets are rendered on the sub-grid in sub-grid units", "[render][evaluation]") {
    GridMetadata grid = squareGrid(9, 16);
    grid.focusRange = FocusRange{-1.0f, 1.0f};
    const LightField full = makeSyntheticLightField(planeScene(0.0f), grid);
    FocusSettings settings;
    settings.method = FocusMethod::Blend;
    settings.fixedFocus = 0.5f;
    settings.range = FocusRange{-2.0f, 2.0f};

    Requests requests;
    int factoryCalls = 0;
    std::vector<std::pair<int, int>> progress;
    const EvaluationResult result = evaluateStride(
        full, 4,
        [&](const LightField& inputs) {
            ++factoryCalls;
            CHECK(inputs.grid.columns == 3);
            CHECK(inputs.grid.focusRange == FocusRange{-4.0f, 4.0f});
            return std::make_unique<RecordingRenderer>(inputs.grid, requests);
        },
        settings, [&](int done, int total) { progress.emplace_back(done, total); });

    CHECK(factoryCalls == 1);
    REQUIRE(requests.positions.size() == 4);
    CHECK(requests.positions[0].column == 0.5f);
    CHECK(requests.positions[0].row == 0.5f);
    CHECK(requests.positions[3].column == 1.5f);
    CHECK(requests.positions[3].row == 1.5f);
    // Full-grid disparities become per-sub-grid-step disparities.
    CHECK(requests.lastSettings.fixedFocus == 2.0f);
    CHECK(requests.lastSettings.range == FocusRange{-8.0f, 8.0f});

    CHECK(result.stride == 4);
    CHECK(result.inputColumns == 3);
    CHECK(result.inputRows == 3);
    REQUIRE(result.targets.size() == 4);
    CHECK(result.targets[1].column == 6);
    CHECK(result.targets[1].row == 2);
    CHECK(result.medianTotalMs == Approx(2.5)); // median of 1, 2, 3, 4
    CHECK(progress == std::vector<std::pair<int, int>>{{0, 4}, {1, 4}, {2, 4}, {3, 4}, {4, 4}});
    CHECK(std::isfinite(result.meanPsnr));
}

TEST_CASE("Evaluation: the CPU reference on a layered scene beats a fixed focus", "[render][evaluation]") {
    const LightField full = makeSyntheticLightField(layeredScene(64, 64), squareGrid(5, 64));
    const RendererFactory cpu = [](const LightField& inputs) {
        return std::make_unique<CpuRenderer>(inputs);
    };
    FocusSettings perPixel;
    perPixel.hypotheses = 16;
    const EvaluationResult scan = evaluateStride(full, 2, cpu, perPixel);
    FocusSettings blend;
    blend.method = FocusMethod::Blend;
    const EvaluationResult fixed = evaluateStride(full, 2, cpu, blend);

    REQUIRE(scan.targets.size() == 4);
    CHECK(scan.meanPsnr > 30.0);
    CHECK(scan.meanSsim > 0.9);
    CHECK(scan.meanPsnr > fixed.meanPsnr + 2.0);
    CHECK(scan.medianTotalMs > 0.0);
    for (const TargetResult& target : scan.targets) {
        CHECK(target.psnr > 28.0);
        CHECK(target.range.min == Approx(-2.0)); // the scene's range, doubled on the stride-2 sub-grid
        CHECK(target.range.max == Approx(3.0));
    }

    // A renderer built by the caller on the sub-grid gives the same figures.
    CpuRenderer renderer(subGrid(full, 2));
    const EvaluationResult again = evaluateStride(full, 2, renderer, perPixel);
    CHECK(again.meanPsnr == Approx(scan.meanPsnr));
}

TEST_CASE("Evaluation: PSNR over masks splits the error by region", "[render][evaluation]") {
    const LightField full = makeSyntheticLightField(layeredScene(32, 32), squareGrid(5, 32));
    const RendererFactory cpu = [](const LightField& inputs) {
        return std::make_unique<CpuRenderer>(inputs);
    };
    FocusSettings blend; // a fixed focus leaves errors that differ from region to region
    blend.method = FocusMethod::Blend;
    const std::size_t pixels = 32 * 32;
    EvaluationMask every{"every", std::vector<std::uint8_t>(pixels, 1)};
    EvaluationMask left{"left", std::vector<std::uint8_t>(pixels, 0)};
    EvaluationMask right{"right", std::vector<std::uint8_t>(pixels, 0)};
    for (std::size_t i = 0; i < pixels; ++i) {
        (i % 32 < 16 ? left : right).inside[i] = 1;
    }
    const std::vector<EvaluationMask> masks{every, left, right};
    const EvaluationResult result = evaluateStride(full, 2, cpu, blend, {}, masks);

    CHECK(result.maskNames == std::vector<std::string>{"every", "left", "right"});
    REQUIRE(result.meanMaskPsnr.size() == 3);
    // The mask of every pixel is the whole image's PSNR; the two halves' mean squared errors average to it.
    CHECK(result.meanMaskPsnr[0] == Approx(result.meanPsnr));
    for (const TargetResult& target : result.targets) {
        REQUIRE(target.maskPsnr.size() == 3);
        const double mseLeft = std::pow(10.0, -target.maskPsnr[1] / 10.0);
        const double mseRight = std::pow(10.0, -target.maskPsnr[2] / 10.0);
        CHECK(-10.0 * std::log10(0.5 * (mseLeft + mseRight)) == Approx(target.psnr));
    }

    const std::vector<EvaluationMask> wrong{{"small", std::vector<std::uint8_t>(16, 1)}};
    CHECK_THROWS_WITH(evaluateStride(full, 2, cpu, blend, {}, wrong),
                      Contains("mask 'small' has 16 pixels, the views have 32 x 32"));
}
