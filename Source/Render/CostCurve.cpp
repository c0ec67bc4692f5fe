#include "Render/CostCurve.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

void applySaddleDetection(std::span<float> costs, float sensitivity) {
    const int n = int(costs.size());
    float previous = n > 0 ? costs[0] : 0.0f; // original value of costs[k - 1]
    for (int k = 1; k + 1 < n; ++k) {
        const float current = costs[std::size_t(k)];
        const float next = costs[std::size_t(k + 1)];
        if (current < previous && current < next) {
            costs[std::size_t(k)] =
                current - sensitivity * (std::abs(current - previous) + std::abs(current - next));
        }
        previous = current;
    }
}

void applyBorderDetection(std::span<float> costs, int checkCount, float threshold, float tolerance) {
    const int n = int(costs.size());
    if (checkCount < 2 || checkCount > n) {
        return;
    }
    const bool atEnd = costs[0] > costs[std::size_t(n - 1)];
    const int first = atEnd ? n - checkCount : 0;
    const int extreme = atEnd ? n - 1 : 0;
    if (!(costs[std::size_t(extreme)] < threshold)) {
        return;
    }
    for (int i = 0; i + 1 < checkCount; ++i) {
        const int j = first + i;
        if (std::abs(costs[std::size_t(j)] - costs[std::size_t(j + 1)]) > tolerance) {
            return;
        }
    }
    costs[std::size_t(extreme)] = -1.0f;
}

int argminIndex(std::span<const float> costs) {
    return int(std::min_element(costs.begin(), costs.end()) - costs.begin());
}

int chooseHypothesis(std::span<float> costs, const FocusSettings& settings) {
    if (settings.saddleDetection) {
        applySaddleDetection(costs, settings.saddleSensitivity);
    }
    if (settings.borderDetection) {
        applyBorderDetection(costs, settings.borderCheckCount, settings.borderThreshold,
                             settings.borderTolerance);
    }
    return argminIndex(costs);
}

} // namespace lf
