#include "Render/FocusRangeEstimate.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

std::vector<float> wideScanDisparities(int width, int height, int count) {
    const float extent = float(std::max(width, height)) / 8.0f;
    std::vector<float> disparities(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const float t = -1.0f + 2.0f * float(i) / float(count - 1);
        disparities[std::size_t(i)] = extent * t * t * t;
    }
    return disparities;
}

CentralCell centralCell(const GridMetadata& grid) {
    return {float(std::max(0, (grid.columns - 2) / 2)) + 0.5f,
            float(std::max(0, (grid.rows - 2) / 2)) + 0.5f};
}

namespace {

// The vertex of the parabola through three points of a cost curve at non-uniform disparities (the wide
// scan's steps grow away from zero), kept between the outer two; the middle point where they do not bend
// upwards.
float parabolaVertex(float x0, float y0, float x1, float y1, float x2, float y2) {
    const float a = (x1 - x0) * (y1 - y2);
    const float b = (x1 - x2) * (y1 - y0);
    const float denominator = a - b;
    if (!(denominator < 0.0f) && !(denominator > 0.0f)) {
        return x1;
    }
    const float vertex = x1 - 0.5f * ((x1 - x0) * a - (x1 - x2) * b) / denominator;
    const bool bendsUp = y0 >= y1 && y2 >= y1 && (y0 > y1 || y2 > y1);
    return bendsUp ? std::clamp(vertex, x0, x2) : x1;
}

} // namespace

FocusRange rangeFromBlockCosts(std::span<const float> blockCosts, std::span<const float> disparities,
                               const RangeEstimateParameters& parameters) {
    const std::size_t n = disparities.size();
    if (n < 3 || blockCosts.empty() || blockCosts.size() % n != 0) {
        fail(Errc::InvalidArgument, "automatic focus range: ", blockCosts.size(),
             " block costs do not match ", n, " hypotheses (at least 3)");
    }
    const std::size_t blocks = blockCosts.size() / n;
    // Each block's minimum between the wide scan's steps. A block whose minimum is an end of the scan has
    // none inside it (a textureless or out-of-view block, or content beyond the scan): it says nothing.
    std::vector<float> minima;
    for (std::size_t b = 0; b < blocks; ++b) {
        const float* costs = blockCosts.data() + b * n;
        const std::size_t k = std::size_t(std::min_element(costs, costs + n) - costs);
        if (k == 0 || k == n - 1) {
            continue;
        }
        minima.push_back(parabolaVertex(disparities[k - 1], costs[k - 1], disparities[k], costs[k],
                                        disparities[k + 1], costs[k + 1]));
    }
    if (minima.empty()) {
        return {disparities.front(), disparities.back()};
    }
    std::sort(minima.begin(), minima.end());
    const std::size_t trimmed =
        std::min((minima.size() - 1) / 2, std::size_t(parameters.trim * float(minima.size())));
    const float lo = minima[trimmed];
    const float hi = minima[minima.size() - 1 - trimmed];
    if (hi > lo) {
        const float margin = parameters.margin * (hi - lo);
        return {std::max(lo - margin, disparities.front()), std::min(hi + margin, disparities.back())};
    }
    // Every block at one disparity: the range reaches the wide scan's next steps around it.
    const auto below =
        std::find_if(disparities.rbegin(), disparities.rend(), [lo](float d) { return d < lo; });
    const auto above = std::find_if(disparities.begin(), disparities.end(), [hi](float d) { return d > hi; });
    return {below == disparities.rend() ? disparities.front() : *below,
            above == disparities.end() ? disparities.back() : *above};
}

float globalFocusFromBlockCosts(std::span<const float> blockCosts, std::span<const float> disparities) {
    const std::size_t n = disparities.size();
    if (n == 0 || blockCosts.size() % n != 0) {
        fail(Errc::InvalidArgument, "best single focus: ", blockCosts.size(), " block costs do not match ", n,
             " hypotheses");
    }
    std::vector<double> totals(n, 0.0);
    for (std::size_t i = 0; i < blockCosts.size(); ++i) {
        totals[i % n] += blockCosts[i];
    }
    return disparities[std::size_t(std::min_element(totals.begin(), totals.end()) - totals.begin())];
}

} // namespace lf
