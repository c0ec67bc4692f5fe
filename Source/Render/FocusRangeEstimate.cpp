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

FocusRange rangeFromBlockCosts(std::span<const float> blockCosts, std::span<const float> disparities,
                               float zLimit) {
    const std::size_t n = disparities.size();
    if (n < 2 || blockCosts.empty() || blockCosts.size() % n != 0) {
        fail(Errc::InvalidArgument, "automatic focus range: ", blockCosts.size(),
             " block costs do not match ", n, " hypotheses");
    }
    const std::size_t blocks = blockCosts.size() / n;
    std::vector<int> best(blocks);
    for (std::size_t b = 0; b < blocks; ++b) {
        const float* costs = blockCosts.data() + b * n;
        best[b] = int(std::min_element(costs, costs + n) - costs);
    }
    double mean = 0.0;
    for (int k : best) {
        mean += disparities[std::size_t(k)];
    }
    mean /= double(blocks);
    double variance = 0.0;
    for (int k : best) {
        variance += (disparities[std::size_t(k)] - mean) * (disparities[std::size_t(k)] - mean);
    }
    const double sigma = std::sqrt(variance / double(blocks));
    int lo = int(n) - 1;
    int hi = 0;
    for (int k : best) {
        const double z = sigma > 0.0 ? std::abs(disparities[std::size_t(k)] - mean) / sigma : 0.0;
        if (z <= zLimit) {
            lo = std::min(lo, k);
            hi = std::max(hi, k);
        }
    }
    lo = std::max(lo - 1, 0);
    hi = std::min(hi + 1, int(n) - 1);
    return {disparities[std::size_t(lo)], disparities[std::size_t(hi)]};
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
