#include "Render/Evaluation.hpp"

#include "Core/CpuTime.hpp"
#include "Core/Error.hpp"
#include "Core/Metrics.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

namespace {

void requireMaskSizes(const LightField& full, std::span<const EvaluationMask> masks) {
    const std::size_t pixels = std::size_t(full.grid.width) * std::size_t(full.grid.height);
    for (const EvaluationMask& mask : masks) {
        if (mask.inside.size() != pixels) {
            fail(Errc::InvalidArgument, "mask '", mask.name, "' has ", mask.inside.size(),
                 " pixels, the views have ", full.grid.width, " x ", full.grid.height);
        }
    }
}

EvaluationResult evaluate(const LightField& full, int stride, const GridMetadata& inputs, Renderer& renderer,
                          const FocusSettings& settings, const ProgressCallback& progress,
                          std::span<const EvaluationMask> masks) {
    requireMaskSizes(full, masks);
    const std::vector<EvaluationTarget> targets = strideTargets(full.grid, stride);
    const FocusSettings subSettings = settingsForSubGrid(settings, stride);
    validate(subSettings);

    EvaluationResult result;
    result.stride = stride;
    result.inputColumns = inputs.columns;
    result.inputRows = inputs.rows;
    const int total = int(targets.size());
    reportProgress(progress, 0, total);
    for (const EvaluationTarget& target : targets) {
        result.targets.push_back(evaluateTarget(full, stride, target, renderer, subSettings, masks));
        reportProgress(progress, int(result.targets.size()), total);
    }

    std::vector<double> totals;
    result.meanMaskPsnr.assign(masks.size(), 0.0);
    for (const TargetResult& entry : result.targets) {
        result.meanPsnr += entry.psnr;
        result.meanSsim += entry.ssim;
        totals.push_back(entry.timings.totalMs());
        for (std::size_t m = 0; m < masks.size(); ++m) {
            result.meanMaskPsnr[m] += entry.maskPsnr[m] / double(total);
        }
    }
    for (const EvaluationMask& mask : masks) {
        result.maskNames.push_back(mask.name);
    }
    result.meanPsnr /= double(total);
    result.meanSsim /= double(total);
    result.medianTotalMs = median(std::move(totals));
    return result;
}

} // namespace

TargetResult evaluateTarget(const LightField& full, int stride, const EvaluationTarget& target,
                            Renderer& subGridRenderer, const FocusSettings& subGridSettings,
                            std::span<const EvaluationMask> masks) {
    TargetResult entry;
    entry.column = target.column;
    entry.row = target.row;
    entry.position = {float(target.column) / float(stride), float(target.row) / float(stride)};
    const double cpuBefore = processCpuMilliseconds();
    const RenderResult rendered = subGridRenderer.render(entry.position, subGridSettings);
    entry.renderCpuMs = processCpuMilliseconds() - cpuBefore;
    const ImageF real = toFloat(full.view(target.column, target.row));
    entry.psnr = psnr(rendered.colour, real);
    entry.ssim = ssim(rendered.colour, real);
    for (const EvaluationMask& mask : masks) {
        entry.maskPsnr.push_back(maskedPsnr(rendered.colour, real, mask.inside));
    }
    entry.range = rendered.range;
    entry.timings = rendered.timings;
    entry.colour = rendered.colour;
    entry.focusMap = rendered.focusMap;
    return entry;
}

std::vector<EvaluationTarget> strideTargets(const GridMetadata& grid, int stride) {
    if (stride < 2) {
        fail(Errc::InvalidArgument, "stride must be at least 2, got ", stride,
             " (stride 1 has no views between the inputs)");
    }
    // The last input index along an axis; a target needs an input cell around it, i.e. the input at
    // the next multiple of the stride must exist.
    const int lastColumn = (grid.columns - 1) / stride * stride;
    const int lastRow = (grid.rows - 1) / stride * stride;
    if (lastColumn < stride || lastRow < stride) {
        fail(Errc::InvalidArgument, "stride ", stride, " leaves fewer than 2 x 2 input views of the ",
             grid.columns, " x ", grid.rows, " grid");
    }
    std::vector<EvaluationTarget> targets;
    const int offset = stride / 2;
    for (int row = offset; row < lastRow; row += stride) {
        for (int column = offset; column < lastColumn; column += stride) {
            targets.push_back({column, row});
        }
    }
    return targets;
}

FocusSettings settingsForSubGrid(const FocusSettings& settings, int stride) {
    // A disparity is a shift per column step; one sub-grid step is `stride` full-grid steps.
    FocusSettings result = settings;
    const float scale = float(stride);
    if (result.range) {
        result.range = FocusRange{result.range->min * scale, result.range->max * scale};
    }
    result.fixedFocus *= scale;
    result.depthOfField.focusDisparity *= scale;
    result.depthOfField.range *= scale;
    return result;
}

EvaluationResult evaluateStride(const LightField& full, int stride, const RendererFactory& makeRenderer,
                                const FocusSettings& settings, const ProgressCallback& progress,
                                std::span<const EvaluationMask> masks) {
    strideTargets(full.grid, stride); // reject a bad stride or mask before building anything
    requireMaskSizes(full, masks);
    const LightField inputs = subGrid(full, stride);
    const std::unique_ptr<Renderer> renderer = makeRenderer(inputs);
    if (!renderer) {
        fail(Errc::InvalidArgument, "the renderer factory returned no renderer");
    }
    return evaluate(full, stride, inputs.grid, *renderer, settings, progress, masks);
}

EvaluationResult evaluateStride(const LightField& full, int stride, Renderer& subGridRenderer,
                                const FocusSettings& settings, const ProgressCallback& progress) {
    GridMetadata inputs = full.grid;
    inputs.columns = (full.grid.columns - 1) / stride + 1;
    inputs.rows = (full.grid.rows - 1) / stride + 1;
    return evaluate(full, stride, inputs, subGridRenderer, settings, progress, {});
}

} // namespace lf
