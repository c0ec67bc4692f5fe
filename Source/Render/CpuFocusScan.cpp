#include "Render/CpuFocusScan.hpp"

#include "Render/ColourSpace.hpp"
#include "Render/ParallelFor.hpp"
#include "Render/ScanKernel.hpp"
#include "Render/ScanSettings.hpp"

#include <array>
#include <atomic>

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

// What every texel of one pass shares: the sampled level and the scan's constants.
struct LevelScan {
    std::vector<ShiftedView> views;
    float scale = 1.0f; // level px per native px
    DispersionMetric metric = DispersionMetric::Variance;
    EdgeSampling edges = EdgeSampling::Clamp;
    bool occlusion = false;
    std::array<int, LF_MAX_VIEWS> sides{};
    shader::ScanConstants constants{};
};

} // namespace

namespace shader {
namespace {

// Shaders/include/scan_cost.h and scans.h hosted for one thread: focus_scan.comp's main() on the CPU. The
// members named as GLSL's globals and specialisation constants are the shared code's. (In lf::shader, where
// the shared code's names are.)
class CpuScanKernel {
public:
    explicit CpuScanKernel(const LevelScan& level)
        : kMetric(int(level.metric)), kEdges(int(level.edges)), kOcclusion(level.occlusion),
          gScan(level.constants), level_(level) {
        for (std::size_t v = 0; v < level.sides.size(); ++v) {
            gViewSide[v] = level.sides[v];
        }
    }

    // The chosen hypothesis index of the texel centred on native `centre` (scanHypotheses).
    int scan(int method, glm::vec2 centre, glm::ivec2 texel, int coarse) {
        centre_ = centre;
        return scanHypotheses(method, texel, coarse);
    }
    int visits() const { return gBest.visits; }

    const int kMetric;
    const int kEdges;
    const bool kOcclusion;
    ScanConstants gScan;
    // Shift-sum positions: a point at native p is at p − d·(c − c*, ρ(r − r*)) in view (c, r).
    void gatherTap(vec2 offset, float d) {
        const glm::vec2 p = centre_ + offset;
        for (std::size_t v = 0; v < level_.views.size(); ++v) {
            gSamplePosition[v] = (p - d * level_.views[v].offset) * level_.scale;
        }
    }
    vec3 fetchSample(int v, vec2 s) {
        return level_.views[std::size_t(v)].image->sample(s.x, s.y, level_.edges);
    }
#include "dispersion.h"
#include "scan_cost.h"
#include "scans.h"

private:
    const LevelScan& level_;
    glm::vec2 centre_{0.0f};
};

} // namespace
} // namespace shader

namespace {

LevelScan makeLevelScan(const std::vector<CpuView>& images, const GridMetadata& grid, const NovelView& at,
                        const FocusSettings& settings, const FocusRange& range, float scale) {
    LevelScan scan;
    const float rho = float(grid.rowRatio());
    const std::vector<WeightedView> views =
        dispersionViews(grid, at.column, at.row, settings.dispersionViews);
    for (const WeightedView& v : views) {
        scan.views.push_back({&images[std::size_t(v.row) * grid.columns + v.column],
                              {float(v.column) - at.column, (float(v.row) - at.row) * rho}});
    }
    scan.scale = scale;
    scan.metric = settings.dispersion;
    scan.edges = settings.edges;
    scan.occlusion = settings.occlusionDispersion;
    scan.sides = viewSides(views);
    scan.constants = scanConstants(settings, range, grid.width, grid.height, int(scan.views.size()));
    scan.constants.levelSize = glm::vec2(float(images.front().width()), float(images.front().height()));
    return scan;
}

glm::vec2 texelCentre(int x, int y, float nativePerTexel) {
    return {(float(x) + 0.5f) * nativePerTexel, (float(y) + 0.5f) * nativePerTexel};
}

} // namespace

CpuFocusScanResult cpuFocusScan(CpuViewLevels& levels, const GridMetadata& grid, const NovelView& at,
                                const FocusSettings& settings, const FocusRange& range) {
    const int divisor = settings.mapDivisor;
    const int mapWidth = (grid.width + divisor - 1) / divisor;
    const int mapHeight = (grid.height + divisor - 1) / divisor;
    const bool yuv = usesYuv(settings.colourDistance);
    const bool pyramid = settings.scan == ScanMethod::Pyramid;
    const LevelScan full = makeLevelScan(levels.level(yuv, false), grid, at, settings, range, 1.0f);
    CpuFocusScanResult result{ImageF(mapWidth, mapHeight, 1), ImageF(), 0};
    std::atomic<std::uint64_t> evaluations{0};

    // The pyramid's coarse pass: brute force (with the robustness steps) on the coarse level, one texel per
    // 2 x 2 map texels, storing the chosen index.
    ImageF coarse;
    if (pyramid) {
        const LevelScan level = makeLevelScan(levels.level(yuv, true), grid, at, settings, range, 0.5f);
        coarse = ImageF((mapWidth + 1) / 2, (mapHeight + 1) / 2, 1);
        parallelFor(coarse.height, [&](int y) {
            shader::CpuScanKernel kernel(level);
            std::uint64_t rowEvaluations = 0;
            for (int x = 0; x < coarse.width; ++x) {
                const glm::vec2 centre = texelCentre(x, y, 2.0f * float(divisor));
                coarse.at(x, y) = float(kernel.scan(LF_SCAN_PYRAMID_COARSE, centre, {x, y}, 0));
                rowEvaluations += std::uint64_t(kernel.visits());
            }
            evaluations += rowEvaluations;
        });
    }

    const int scan = pyramid ? LF_SCAN_PYRAMID_REFINE : int(settings.scan);
    const bool guide = (full.constants.flags & LF_FLAG_GUIDE) != 0u;
    if (guide) {
        result.guide = ImageF(mapWidth, mapHeight, 3);
    }
    parallelFor(mapHeight, [&](int y) {
        shader::CpuScanKernel kernel(full);
        std::uint64_t rowEvaluations = 0;
        for (int x = 0; x < mapWidth; ++x) {
            const int centreIndex = pyramid ? int(coarse.at(x / 2, y / 2) + 0.5f) : 0;
            const int best = kernel.scan(scan, texelCentre(x, y, float(divisor)), {x, y}, centreIndex);
            const float d = kernel.hypothesisAt(kernel.chosenIndex(best));
            result.map.at(x, y) = d;
            if (guide) {
                const glm::vec3 colour = kernel.consensusColour(d);
                float* out = result.guide.pixel(x, y);
                out[0] = colour.x;
                out[1] = colour.y;
                out[2] = colour.z;
            }
            rowEvaluations += std::uint64_t(kernel.visits());
        }
        evaluations += rowEvaluations;
    });
    result.costEvaluations = evaluations;
    return result;
}

} // namespace lf
