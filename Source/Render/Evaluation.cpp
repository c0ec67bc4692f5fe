#include "Render/Evaluation.hpp"

#include "Core/Error.hpp"
#include "Core/Metrics.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

namespace {

EvaluationResult evaluate(const LightField& full, int stride, const GridMetadata& inputs, Renderer& renderer,
                          const FocusSettings& settings, const ProgressCallback& progress) {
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
        result.targets.push_back(evaluateTarget(full, stride, target, renderer, subSettings));
        reportProgress(progress, int(result.targets.size()), total);
    }

    std::vector<double> totals;
    for (const TargetResult& entry : result.targets) {
        result.meanPsnr += entry.psnr;
        result.meanSsim += entry.ssim;
        totals.push_back(entry.timings.totalMs());
    }
    result.meanPsnr /= double(total);
    result.meanSsim /= double(total);
    result.medianTotalMs = median(std::move(totals));
    return result;
}

} // namespace

TargetResult evaluateTarget(const LightField& full, int stride, const EvaluationTarget& target,
                            Renderer& subGridRenderer, const FocusSettings& subGridSettings) {
    TargetResult entry;
    entry.column = target.column;
    entry.row = target.row;
    entry.position = {float(target.column) / float(stride), float(target.row) / float(stride)};
    const RenderResult rendered = subGridRenderer.render(entry.position, subGridSettings);
    const ImageF real = toFloat(full.view(target.column, target.row));
    entry.psnr = psnr(rendered.colour, real);
    entry.ssim = ssim(rendered.colour, real);
    entry.range = rendered.range;
    entry.timings = rendered.timings;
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
                                const FocusSettings& settings, const ProgressCallback& progress) {
    strideTargets(full.grid, stride); // reject a bad stride before building anything
    const LightField inputs = subGrid(full, stride);
    const std::unique_ptr<Renderer> renderer = makeRenderer(inputs);
    if (!renderer) {
        fail(Errc::InvalidArgument, "the renderer factory returned no renderer");
    }
    return evaluate(full, stride, inputs.grid, *renderer, settings, progress);
}

EvaluationResult evaluateStride(const LightField& full, int stride, Renderer& subGridRenderer,
                                const FocusSettings& settings, const ProgressCallback& progress) {
    GridMetadata inputs = full.grid;
    inputs.columns = (full.grid.columns - 1) / stride + 1;
    inputs.rows = (full.grid.rows - 1) / stride + 1;
    return evaluate(full, stride, inputs, subGridRenderer, settings, progress);
}

} // namespace lf
