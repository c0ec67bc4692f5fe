#pragma once
// The focus scan's shared maths (Shaders/include/*.h: GLSL that also compiles as C++, see lf_shared.h) hosted
// in C++. A hosted header keeps per-invocation globals and calls functions its includer defines, so C++
// includes it inside a class body: an instance is one invocation's state (the GLSL globals are members),
// and the CPU reference runs the GPU's source, one texel at a time on each thread.
#include "lf_shared.h"

#include "colour_distance.h"
#include "cost_curve.h"
#include "edge_addressing.h"
#include "welford.h"

namespace lf::shader {

// dispersion.h: the dispersion metrics of a set of samples (lf::Dispersion wraps it).
class DispersionKernel {
public:
#include "dispersion.h"
};

// scans.h over a C++ callable: `cost(k)` is the cost of hypothesis k, evaluated once per visit.
template <class Cost>
class ScanVisitor {
public:
    ScanVisitor(Cost& cost, const ScanConstants& constants) : gScan(constants), cost_(cost) { scanBegin(); }

    int best() const { return gBest.index; }
    int visits() const { return gBest.visits; }

    ScanConstants gScan;
    float hypothesisCost(int k) { return cost_(k); }
#include "scans.h"

private:
    Cost& cost_;
};

} // namespace lf::shader
