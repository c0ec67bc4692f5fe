#pragma once
// The Pareto front of configurations measured by a cost to minimise (time) and a quality to maximise
// (PSNR): a point is on the front when no other point is at least as good in both and better in one.
#include <span>
#include <vector>

namespace lf::tools {

struct CostQuality {
    double cost = 0.0;
    double quality = 0.0;
};

// One flag per point, in the order given. Equal points are all on the front (none dominates another).
// Points with a non-finite cost or quality are never on it and dominate nothing.
std::vector<bool> paretoFront(std::span<const CostQuality> points);

} // namespace lf::tools
