#include "Render/CpuFocusScan.hpp"

#include "Render/BlockPattern.hpp"
#include "Render/ColourSpace.hpp"
#include "Render/CostCurve.hpp"
#include "Render/Dispersion.hpp"
#include "Render/ParallelFor.hpp"
#include "Render/ScanMethods.hpp"

#include <atomic>
#include <span>

namespace lf {

CpuViewLevels::CpuViewLevels(std::vector<CpuView> rgb) {
    levels_[0][0] = std::move(rgb);
}

const std::vector<CpuView>& CpuViewLevels::level(bool yuv, bool coarse) {
    std::vector<CpuView>& out = levels_[yuv ? 1 : 0][coarse ? 1 : 0];
    if (out.empty()) {
        // Down-sampled first, then converted, as view_prepare.comp does (both linear).
        const std::vector<CpuView>& source = yuv ? level(false, coarse) : rgb();
        out.reserve(source.size());
        for (const CpuView& view : source) {
            out.push_back(yuv ? toYuv(view) : downsampled(view));
        }
    }
    return out;
}

namespace {

// One dispersion view: its image and its shift per unit of disparity (ViewSet.yz on the GPU).
struct ShiftedView {
    const CpuView* image;
    glm::vec2 offset; // (c − c*, (r − r*)·ρ)
};

// The scan's inputs for one level, shared by every texel.
struct LevelScan {
    std::vector<ShiftedView> views;
    std::span<const glm::vec2> taps;
    float radius = 0.0f; // native px
    float scale = 1.0f;  // level px per native px
    FocusRange range;
    int hypotheses = 0;
    DispersionMetric metric = DispersionMetric::Variance;
    glm::vec3 weights{1.0f};
    EdgeSampling edges = EdgeSampling::Clamp;

    float hypothesis(int k) const { return hypothesisDisparity(range, k, hypotheses); }

    float tapDispersion(glm::vec2 p, float d) const {
        int inside = 0;
        if (edges == EdgeSampling::Blend) {
            for (const ShiftedView& v : views) {
                const glm::vec2 s = (p - d * v.offset) * scale;
                inside += insideImage(s.x, s.y, v.image->width(), v.image->height()) ? 1 : 0;
            }
        }
        const bool dropOutside = inside >= 2;
        Dispersion dispersion(metric, weights);
        for (const ShiftedView& v : views) {
            const glm::vec2 s = (p - d * v.offset) * scale;
            if (dropOutside && !insideImage(s.x, s.y, v.image->width(), v.image->height())) {
                continue;
            }
            dispersion.add(v.image->sample(s.x, s.y, edges));
        }
        return dispersion.value();
    }

    // The cost of hypothesis k at native position `centre`: the mean of the per-tap dispersions.
    float cost(glm::vec2 centre, int k) const {
        const float d = hypothesis(k);
        float sum = 0.0f;
        for (const glm::vec2& tap : taps) {
            sum += tapDispersion(centre + tap * radius, d);
        }
        return sum / float(taps.size());
    }
};

LevelScan makeLevelScan(const std::vector<CpuView>& images, const GridMetadata& grid, const NovelView& at,
                        const FocusSettings& settings, const FocusRange& range, float scale) {
    LevelScan scan;
    const float rho = float(grid.rowRatio());
    for (const WeightedView& v : dispersionViews(grid, at.column, at.row, settings.dispersionViews)) {
        scan.views.push_back({&images[std::size_t(v.row) * grid.columns + v.column],
                              {float(v.column) - at.column, (float(v.row) - at.row) * rho}});
    }
    scan.taps = blockTaps(settings.block);
    scan.radius = blockRadiusFor(settings, grid.width, grid.height);
    scan.scale = scale;
    scan.range = range;
    scan.hypotheses = settings.hypotheses;
    scan.metric = settings.dispersion;
    scan.weights = distanceWeights(settings.colourDistance, settings.lumaWeight);
    scan.edges = settings.edges;
    return scan;
}

glm::vec2 texelCentre(int x, int y, float nativePerTexel) {
    return {(float(x) + 0.5f) * nativePerTexel, (float(y) + 0.5f) * nativePerTexel};
}

// Brute force over every hypothesis with the robustness steps (saddle, border): the chosen index.
int bruteForceIndex(const LevelScan& scan, glm::vec2 centre, const FocusSettings& settings,
                    std::vector<float>& costs) {
    costs.resize(std::size_t(scan.hypotheses));
    for (int k = 0; k < scan.hypotheses; ++k) {
        costs[std::size_t(k)] = scan.cost(centre, k);
    }
    return chooseHypothesis(costs, settings);
}

ScanParameters scanParameters(const FocusSettings& settings) {
    return {settings.hypotheses, settings.earlyTerminationSteps, settings.gradientStarts,
            settings.pyramidRefineSteps};
}

} // namespace

CpuFocusScanResult cpuFocusScan(CpuViewLevels& levels, const GridMetadata& grid, const NovelView& at,
                                const FocusSettings& settings, const FocusRange& range) {
    const int divisor = settings.mapDivisor;
    const int mapWidth = (grid.width + divisor - 1) / divisor;
    const int mapHeight = (grid.height + divisor - 1) / divisor;
    const int n = settings.hypotheses;
    const bool yuv = usesYuv(settings.colourDistance);
    const LevelScan full = makeLevelScan(levels.level(yuv, false), grid, at, settings, range, 1.0f);
    const ScanParameters parameters = scanParameters(settings);
    CpuFocusScanResult result{ImageF(mapWidth, mapHeight, 1), 0};
    std::atomic<std::uint64_t> evaluations{0};

    // The pyramid's coarse pass: brute force (with the robustness steps) on the coarse level, one texel per
    // 2 x 2 map texels.
    ImageF coarse;
    if (settings.scan == ScanMethod::Pyramid) {
        const LevelScan level = makeLevelScan(levels.level(yuv, true), grid, at, settings, range, 0.5f);
        coarse = ImageF((mapWidth + 1) / 2, (mapHeight + 1) / 2, 1);
        parallelFor(coarse.height, [&](int y) {
            std::vector<float> costs;
            for (int x = 0; x < coarse.width; ++x) {
                coarse.at(x, y) =
                    float(bruteForceIndex(level, texelCentre(x, y, 2.0f * float(divisor)), settings, costs));
            }
        });
        evaluations += std::uint64_t(coarse.width) * std::uint64_t(coarse.height) * std::uint64_t(n);
    }

    parallelFor(mapHeight, [&](int y) {
        std::vector<float> costs;
        std::uint64_t rowEvaluations = 0;
        for (int x = 0; x < mapWidth; ++x) {
            const glm::vec2 centre = texelCentre(x, y, float(divisor));
            int best = 0;
            if (settings.scan == ScanMethod::BruteForce) {
                best = bruteForceIndex(full, centre, settings, costs);
                rowEvaluations += std::uint64_t(n);
            } else {
                auto cost = [&](int k) {
                    return full.cost(centre, k);
                };
                ScanVisitor<decltype(cost)> scan = settings.scan == ScanMethod::Pyramid
                                                       ? ScanVisitor<decltype(cost)>(cost)
                                                       : runScan(settings.scan, parameters, {x, y}, cost);
                if (settings.scan == ScanMethod::Pyramid) {
                    scan.refine(n, int(coarse.at(x / 2, y / 2) + 0.5f), parameters.refineSteps);
                }
                best = scan.best();
                rowEvaluations += std::uint64_t(scan.visits());
            }
            result.map.at(x, y) = full.hypothesis(best);
        }
        evaluations += rowEvaluations;
    });
    result.costEvaluations = evaluations;
    return result;
}

} // namespace lf
