#include "Node/NodeTypes.hpp"

#include "Render/BlockPattern.hpp"

namespace lf::node {

namespace {

// Image loads per texel of one filter pass, as its shader is written.
double filterLoads(MapFilter filter) {
    switch (filter) {
    case MapFilter::Median:
        return 9.0;
    case MapFilter::Kuwahara:
        return 72.0; // four 3 x 3 quadrants, each read for its mean and again for its variance
    case MapFilter::SymmetricNearestNeighbour:
        return 9.0;
    case MapFilter::WeightedMedian:
        return 50.0; // 5 x 5 map values and their guide colours
    }
    return 0.0;
}

// Hypotheses the live scan costs per focus-map texel.
double liveHypotheses(const FocusSettings& focus) {
    if (focus.scan != ScanMethod::Pyramid)
        return double(focus.hypotheses);
    return double(focus.hypotheses) / 4.0 + double(2 * focus.pyramidRefineSteps + 1);
}

} // namespace

FetchCounts fetchesPerPixel(FocusMode mode, const NodeSettings& settings, float mapScale) {
    constexpr double kViews = 4.0;
    constexpr double kBilinear = 4.0; // manual bilinear reads of an R32F map
    const FocusSettings& focus = settings.focus;
    const double taps = double(blockTaps(focus.block).size());
    const double texelsPerPixel = 1.0 / (double(mapScale) * double(mapScale));
    double chain = 0.0;
    for (const MapFilter filter : focus.filters)
        chain += filterLoads(filter);
    const double reprojection = double(settings.fixedPointIterations) * kBilinear;
    const double narrowScan = double(2 * settings.hybridSteps + 1) * taps * kViews;
    FetchCounts counts;
    switch (mode) {
    case FocusMode::Live:
        if (focus.method == FocusMethod::PerPixel) {
            counts.focus = liveHypotheses(focus) * taps * kViews * texelsPerPixel;
            counts.filter = chain * texelsPerPixel;
        }
        break;
    case FocusMode::Precomputed:
        counts.focus = reprojection * texelsPerPixel;
        break;
    case FocusMode::Hybrid:
        counts.focus = (reprojection + narrowScan) * texelsPerPixel;
        counts.filter = chain * texelsPerPixel;
        break;
    }
    counts.composite = kViews + kBilinear;
    return counts;
}

} // namespace lf::node
