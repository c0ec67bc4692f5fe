#include "Tools/ParetoFront.hpp"

#include <cmath>

namespace lf::tools {

namespace {

bool finite(const CostQuality& p) {
    return std::isfinite(p.cost) && std::isfinite(p.quality);
}

bool dominates(const CostQuality& a, const CostQuality& b) {
    return a.cost <= b.cost && a.quality >= b.quality && (a.cost < b.cost || a.quality > b.quality);
}

} // namespace

std::vector<bool> paretoFront(std::span<const CostQuality> points) {
    // Quadratic, which is nothing for the tens of configurations a benchmark compares.
    std::vector<bool> front(points.size(), false);
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (!finite(points[i])) {
            continue;
        }
        bool dominated = false;
        for (std::size_t j = 0; j < points.size() && !dominated; ++j) {
            dominated = j != i && finite(points[j]) && dominates(points[j], points[i]);
        }
        front[i] = !dominated;
    }
    return front;
}

} // namespace lf::tools
