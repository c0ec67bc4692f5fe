#include "Display/GhostWidth.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace lf::display {

std::vector<float> focusHypotheses(const FocusRange& range, int count) {
    if (count < 2)
        fail(Errc::InvalidArgument, "an autofocus needs at least 2 hypotheses, got ", count);
    if (!(range.max > range.min))
        fail(Errc::InvalidArgument, "autofocus range ", range.min, "..", range.max, " is empty");
    std::vector<float> hypotheses(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)
        hypotheses[std::size_t(k)] = range.min + (range.max - range.min) * float(k) / float(count - 1);
    return hypotheses;
}

GhostStatistics ghostStatistics(const ImageF& focusMap, float zeroParallax, float pixelsPerDisparity) {
    std::vector<float> widths;
    widths.reserve(focusMap.data.size());
    for (int y = 0; y < focusMap.height; ++y)
        for (int x = 0; x < focusMap.width; ++x)
            if (const float d = focusMap.at(x, y); std::isfinite(d))
                widths.push_back(ghostWidth(d, zeroParallax, pixelsPerDisparity));
    GhostStatistics stats;
    if (widths.empty())
        return stats;
    auto quantile = [&](double q) {
        const std::size_t k = std::min(widths.size() - 1, std::size_t(q * double(widths.size() - 1) + 0.5));
        std::nth_element(widths.begin(), widths.begin() + std::ptrdiff_t(k), widths.end());
        return widths[k];
    };
    stats.median = quantile(0.5);
    stats.p90 = quantile(0.9);
    stats.max = *std::max_element(widths.begin(), widths.end());
    stats.visibleFraction =
        float(std::count_if(widths.begin(), widths.end(), [](float w) { return w >= 1.0f; })) /
        float(widths.size());
    return stats;
}

FocusChoice ghostFocus(const ImageF& focusMap, const std::vector<float>& hypotheses, float pixelsPerDisparity,
                       const GhostFocusOptions& options) {
    if (hypotheses.size() < 2)
        fail(Errc::InvalidArgument, "the ghost autofocus needs at least 2 hypotheses");
    if (focusMap.channels != 1 || focusMap.empty())
        fail(Errc::InvalidArgument, "the ghost autofocus needs a one-channel focus map");
    if (options.histogramBins < 2)
        fail(Errc::InvalidArgument, "the ghost autofocus needs at least 2 histogram bins");
    // The map's weighted histogram over the span of its values and the hypotheses.
    float low = std::min(hypotheses.front(), hypotheses.back());
    float high = std::max(hypotheses.front(), hypotheses.back());
    for (float d : focusMap.data)
        if (std::isfinite(d)) {
            low = std::min(low, d);
            high = std::max(high, d);
        }
    const int bins = options.histogramBins;
    const double binWidth = std::max(1e-6, double(high - low) / bins);
    std::vector<double> weight(std::size_t(bins), 0.0);
    const double cx = 0.5 * focusMap.width;
    const double cy = 0.5 * focusMap.height;
    const double sigma = 0.25 * std::hypot(double(focusMap.width), double(focusMap.height));
    for (int y = 0; y < focusMap.height; ++y)
        for (int x = 0; x < focusMap.width; ++x) {
            const float d = focusMap.at(x, y);
            if (!std::isfinite(d))
                continue;
            double w = 1.0;
            if (options.centreWeighted) {
                const double dx = x + 0.5 - cx;
                const double dy = y + 0.5 - cy;
                w = std::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma));
            }
            const int bin = std::clamp(int((d - low) / binWidth), 0, bins - 1);
            weight[std::size_t(bin)] += w;
        }
    FocusChoice choice;
    choice.hypotheses = hypotheses;
    choice.costs.assign(hypotheses.size(), 0.0);
    for (std::size_t k = 0; k < hypotheses.size(); ++k)
        for (int b = 0; b < bins; ++b) {
            const float centre = float(low + (b + 0.5) * binWidth);
            choice.costs[k] += weight[std::size_t(b)] * ghostWidth(centre, hypotheses[k], pixelsPerDisparity);
        }
    choice.index = int(std::min_element(choice.costs.begin(), choice.costs.end()) - choice.costs.begin());
    choice.focus = hypotheses[std::size_t(choice.index)];
    return choice;
}

} // namespace lf::display
