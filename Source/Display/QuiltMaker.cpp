#include "Display/QuiltMaker.hpp"

#include "Core/Error.hpp"
#include "Display/Interleave.hpp"

#include <algorithm>
#include <chrono>

namespace lf::display {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace

QuiltProduct makeQuilt(Renderer& renderer, const GridMetadata& grid, const QuiltRequest& request,
                       GpuInterleave* interleaver, const ProgressCallback& progress) {
    validate(request.layout);
    validate(request.cameras, grid);
    const bool needsCalibration =
        request.interleaveResult || (!request.zeroParallax && !request.autofocus.empty() &&
                                     std::find(request.autofocus.begin(), request.autofocus.end(),
                                               AutofocusMethod::EdgeEnergy) != request.autofocus.end());
    if (needsCalibration && !request.calibration)
        fail(Errc::InvalidArgument,
             request.interleaveResult
                 ? "an interleaved image needs a calibration"
                 : "the edge-energy autofocus needs a calibration (it measures the interleaved image)");
    if (!request.zeroParallax && request.autofocus.empty())
        fail(Errc::InvalidArgument, "no zero-parallax plane: give one or an autofocus method");

    QuiltProduct product;
    const int views = request.layout.viewCount();
    DisplayViewSet set =
        renderDisplayViews(renderer, grid, views, request.cameras, request.rendering, progress);
    product.views = set.views;
    product.range = set.range;
    product.renderMs = set.rendererMs;
    product.ghostPixelsPerDisparity = ghostPixelsPerDisparity(set.views, request.layout, grid, request.fit);

    auto interleaveQuilt = [&](const ImageRGBA8& quilt) -> InterleaveWithShifts {
        if (interleaver) {
            interleaver->setQuilt(quilt, request.layout);
            return [&](std::span<const float> shifts) {
                return interleaver->interleave(*request.calibration, shifts);
            };
        }
        return [&, quilt](std::span<const float> shifts) {
            return interleave(quilt, request.layout, *request.calibration, shifts);
        };
    };

    if (request.zeroParallax) {
        product.zeroParallax = *request.zeroParallax;
    } else {
        const std::vector<float> hypotheses =
            focusHypotheses(request.autofocusRange.value_or(set.range), request.autofocusHypotheses);
        AutofocusContext context;
        context.views = &set;
        context.layout = request.layout;
        context.fit = request.fit;
        context.grid = grid;
        context.dog = request.dog;
        const bool edges = std::find(request.autofocus.begin(), request.autofocus.end(),
                                     AutofocusMethod::EdgeEnergy) != request.autofocus.end();
        ImageRGBA8 baseQuilt;
        if (edges) {
            baseQuilt = quiltAt(set, request.layout, request.fit, 0.0f);
            context.interleave = interleaveQuilt(baseQuilt);
        }
        // The methods take turns, so a machine whose speed drifts slows them alike; the median time is kept.
        std::vector<std::vector<double>> times(request.autofocus.size());
        for (int repeat = 0; repeat < std::max(1, request.autofocusRepeats); ++repeat)
            for (std::size_t m = 0; m < request.autofocus.size(); ++m) {
                AutofocusResult result = autofocus(request.autofocus[m], context, hypotheses);
                times[m].push_back(result.milliseconds);
                if (repeat == 0)
                    product.autofocus.emplace_back(request.autofocus[m], std::move(result));
            }
        for (std::size_t m = 0; m < times.size(); ++m) {
            std::sort(times[m].begin(), times[m].end());
            product.autofocus[m].second.milliseconds = times[m][times[m].size() / 2];
        }
        product.zeroParallax = product.autofocus.front().second.choice.focus;
    }
    product.ghost =
        ghostStatistics(set.centreFocusMap, product.zeroParallax, product.ghostPixelsPerDisparity);

    if (request.depthOfField) {
        // Alg. 12: a focused pixel near the middle of the focused ones; "focused" = ghost under 1 px.
        const float tolerance =
            product.ghostPixelsPerDisparity > 0.0f ? 1.0f / product.ghostPixelsPerDisparity : 0.5f;
        product.depthOfFieldPoint =
            depthOfFieldFocusPoint(set.centreFocusMap, product.zeroParallax, tolerance);
        FocusSettings blurred = request.rendering;
        blurred.depthOfField.enabled = true;
        blurred.depthOfField.focusDisparity =
            product.depthOfFieldPoint ? product.depthOfFieldPoint->disparity : product.zeroParallax;
        blurred.depthOfField.range = tolerance;
        blurred.depthOfField.maxKernelRadius = request.depthOfFieldTaps;
        if (!blurred.range)
            blurred.range = set.range; // the same scan range as the first pass
        validate(blurred);
        set = renderDisplayViews(renderer, grid, views, request.cameras, blurred, progress);
        product.renderMs += set.rendererMs;
    }

    product.quilt = quiltAt(set, request.layout, request.fit, product.zeroParallax);
    if (request.interleaveResult) {
        const auto start = std::chrono::steady_clock::now();
        product.panel = interleaveQuilt(product.quilt)({});
        product.interleaveMs = millisecondsSince(start);
    }
    return product;
}

} // namespace lf::display
