#include "Render/CpuRenderer.hpp"

#include "Core/Error.hpp"
#include "Render/CpuSampling.hpp"
#include "Render/DepthOfFieldBlur.hpp"
#include "Render/Dispersion.hpp"
#include "Render/FocusRangeEstimate.hpp"
#include "Render/MapFilters.hpp"
#include "Render/ParallelFor.hpp"
#include "Render/ScanKernel.hpp"

#include "view_blend.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace lf {

namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Where output pixel (x, y) samples view v at disparity d (the GPU's centre − d · ViewSet.yz).
glm::vec2 synthesisSample(int x, int y, float d, const WeightedView& v, const NovelView& at, float rho) {
    return {float(x) + 0.5f - d * (float(v.column) - at.column),
            float(y) + 0.5f - d * ((float(v.row) - at.row) * rho)};
}

std::vector<CpuView> floatViews(const LightField& lightField) {
    if (lightField.views.size() != std::size_t(lightField.grid.viewCount())) {
        fail(Errc::InvalidArgument, "light field has ", lightField.views.size(), " views, its grid needs ",
             lightField.grid.viewCount());
    }
    std::vector<CpuView> views;
    views.reserve(lightField.views.size());
    for (const ImageRGBA8& image : lightField.views) {
        views.emplace_back(image);
    }
    return views;
}

} // namespace

CpuRenderer::CpuRenderer(const LightField& lightField)
    : grid_(lightField.grid), levels_(floatViews(lightField)) {}

CpuRenderer::~CpuRenderer() = default;

const CpuView& CpuRenderer::view(int column, int row) const {
    return levels_.rgb()[std::size_t(row) * grid_.columns + column];
}

std::vector<float> CpuRenderer::blockCosts(const NovelView& at, std::span<const float> disparities) const {
    const auto four = nearestFourViews(grid_, at.column, at.row);
    const float rho = float(grid_.rowRatio());
    const int blocksX = (grid_.width + kRangeBlockSize - 1) / kRangeBlockSize;
    const int blocksY = (grid_.height + kRangeBlockSize - 1) / kRangeBlockSize;
    const std::size_t n = disparities.size();
    std::vector<float> costs(std::size_t(blocksX) * blocksY * n, 0.0f);
    parallelFor(blocksX * blocksY, [&](int block) {
        const int bx = block % blocksX;
        const int by = block / blocksX;
        const int x1 = std::min(grid_.width, (bx + 1) * kRangeBlockSize);
        const int y1 = std::min(grid_.height, (by + 1) * kRangeBlockSize);
        const float pixels = float((x1 - bx * kRangeBlockSize) * (y1 - by * kRangeBlockSize));
        for (std::size_t k = 0; k < n; ++k) {
            const float d = disparities[k];
            float sum = 0.0f;
            for (int y = by * kRangeBlockSize; y < y1; ++y) {
                for (int x = bx * kRangeBlockSize; x < x1; ++x) {
                    Dispersion dispersion(DispersionMetric::Variance, glm::vec3(1.0f));
                    for (const WeightedView& v : four) {
                        const float sx = float(x) + 0.5f - d * (float(v.column) - at.column);
                        const float sy = float(y) + 0.5f - d * rho * (float(v.row) - at.row);
                        dispersion.add(view(v.column, v.row).sample(sx, sy));
                    }
                    sum += dispersion.value();
                }
            }
            costs[std::size_t(block) * n + k] = sum / pixels;
        }
    });
    return costs;
}

FocusRange CpuRenderer::automaticRange() const {
    if (automaticRange_) {
        return *automaticRange_;
    }
    const CentralCell centre = centralCell(grid_);
    const std::vector<float> disparities = wideScanDisparities(grid_.width, grid_.height);
    automaticRange_ = rangeFromBlockCosts(blockCosts({centre.column, centre.row}, disparities), disparities);
    return *automaticRange_;
}

ImageF CpuRenderer::focusScan(const NovelView& at, const FocusSettings& settings, const FocusRange& range,
                              std::uint64_t* costEvaluations) {
    CpuFocusScanResult scan = cpuFocusScan(levels_, grid_, at, settings, range);
    if (costEvaluations) {
        *costEvaluations = scan.costEvaluations;
    }
    return std::move(scan.map);
}

ImageF CpuRenderer::synthesise(const NovelView& at, const ImageF& focusMap,
                               const ViewBlending& blending) const {
    const auto four = nearestFourViews(grid_, at.column, at.row);
    const float rho = float(grid_.rowRatio());
    const float scaleX = float(focusMap.width) / float(grid_.width);
    const float scaleY = float(focusMap.height) / float(grid_.height);
    const glm::vec2 size(float(grid_.width), float(grid_.height));
    const glm::vec4 weights(four[0].weight, four[1].weight, four[2].weight, four[3].weight);
    ImageF colour(grid_.width, grid_.height, 4, 1.0f);
    parallelFor(grid_.height, [&](int y) {
        for (int x = 0; x < grid_.width; ++x) {
            const float d = sampleMap(focusMap, (float(x) + 0.5f) * scaleX, (float(y) + 0.5f) * scaleY);
            // As synthesis.comp: blend edges drop the views whose sample falls outside and renormalise; the
            // occlusion-aware factors are Shaders/include/view_blend.h's.
            glm::vec3 samples[4];
            glm::vec4 inside(0.0f);
            for (int v = 0; v < 4; ++v) {
                const glm::vec2 s = synthesisSample(x, y, d, four[std::size_t(v)], at, rho);
                inside[v] = insideImage(s, size) ? 1.0f : 0.0f;
                const CpuView& source = view(four[std::size_t(v)].column, four[std::size_t(v)].row);
                samples[v] = blending.resampling == Resampling::CatmullRom
                                 ? source.sampleCubic(s.x, s.y, blending.edges)
                                 : source.sample(s.x, s.y, blending.edges);
            }
            const bool dropOutside =
                blending.edges == EdgeSampling::Blend && glm::dot(weights, inside) > 0.0f;
            const glm::vec4 keep = dropOutside ? inside : glm::vec4(1.0f);
            const glm::vec4 w = weights * shader::agreementWeights(samples[0], samples[1], samples[2],
                                                                   samples[3], weights, keep, blending.sigma);
            glm::vec3 sum = w.x * samples[0] + w.y * samples[1] + w.z * samples[2] + w.w * samples[3];
            if (dropOutside || blending.sigma > 0.0f) {
                sum /= w.x + w.y + w.z + w.w;
            }
            float* out = colour.pixel(x, y);
            out[0] = sum.x;
            out[1] = sum.y;
            out[2] = sum.z;
        }
    });
    return colour;
}

RenderResult CpuRenderer::render(const NovelView& at, const FocusSettings& settings) {
    validate(settings);
    RenderResult result;
    auto start = std::chrono::steady_clock::now();
    if (const auto range = configuredRange(settings, grid_)) {
        result.range = *range;
    } else {
        result.range = automaticRange();
        result.timings.rangeMs = millisecondsSince(start);
    }

    start = std::chrono::steady_clock::now();
    ImageF guide;
    switch (settings.method) {
    case FocusMethod::PerPixel: {
        CpuFocusScanResult scan = cpuFocusScan(levels_, grid_, at, settings, result.range);
        result.focusMap = std::move(scan.map);
        result.costEvaluations = scan.costEvaluations;
        guide = halfPrecision(std::move(scan.guide));
        break;
    }
    case FocusMethod::Blend:
        result.focusMap = ImageF(1, 1, 1, settings.fixedFocus);
        break;
    case FocusMethod::Global: {
        std::vector<float> disparities(static_cast<std::size_t>(settings.hypotheses));
        for (int k = 0; k < settings.hypotheses; ++k) {
            disparities[std::size_t(k)] = hypothesisDisparity(result.range, k, settings.hypotheses);
        }
        result.focusMap =
            ImageF(1, 1, 1, globalFocusFromBlockCosts(blockCosts(at, disparities), disparities));
        break;
    }
    }
    result.timings.focusMs = millisecondsSince(start);

    start = std::chrono::steady_clock::now();
    if (settings.method == FocusMethod::PerPixel) {
        result.focusMap =
            applyMapFilters(std::move(result.focusMap), settings.filters, {&guide, settings.guideSigma});
    }
    result.timings.filterMs = millisecondsSince(start);

    start = std::chrono::steady_clock::now();
    result.colour = synthesise(at, result.focusMap, viewBlending(settings));
    result.timings.synthesisMs = millisecondsSince(start);

    if (settings.depthOfField.enabled) {
        start = std::chrono::steady_clock::now();
        result.colour = applyDepthOfField(result.colour, result.focusMap,
                                          defocusKernel(settings.depthOfField, result.range));
        result.timings.postEffectsMs = millisecondsSince(start);
    }
    return result;
}

} // namespace lf
