#include "Node/NodeTypes.hpp"

#include "Render/BlockPattern.hpp"

namespace lf::node {

FetchCounts fetchesPerPixel(FocusMode mode, const NodeSettings& settings, float mapScale) {
    constexpr double kViews = 4.0;
    constexpr double kBilinear = 4.0; // manual bilinear reads of an R32F map
    const double taps = double(blockTaps(settings.focus.block).size());
    const double texelsPerPixel = 1.0 / (double(mapScale) * double(mapScale));
    const double scan = double(settings.focus.hypotheses) * taps * kViews;
    const double reprojection = double(settings.fixedPointIterations) * kBilinear;
    const double narrowScan = double(2 * settings.hybridSteps + 1) * taps * kViews;
    FetchCounts counts;
    switch (mode) {
    case FocusMode::Live:
        counts.focus = scan * texelsPerPixel;
        counts.filter = 9.0 * settings.focus.medianPasses * texelsPerPixel;
        break;
    case FocusMode::Precomputed:
        counts.focus = reprojection * texelsPerPixel;
        break;
    case FocusMode::Hybrid:
        counts.focus = (reprojection + narrowScan) * texelsPerPixel;
        counts.filter = 9.0 * settings.focus.medianPasses * texelsPerPixel;
        break;
    }
    counts.composite = kViews + kBilinear;
    return counts;
}

} // namespace lf::node
