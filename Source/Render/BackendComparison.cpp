#include "Render/BackendComparison.hpp"

#include "Core/Error.hpp"
#include "Core/Metrics.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

namespace {

void requireSameShape(const ImageF& a, const ImageF& b, const char* what) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels ||
        a.data.size() != b.data.size()) {
        fail(Errc::InvalidArgument, "cannot compare ", what, ": ", a.width, " x ", a.height, " x ",
             a.channels, " against ", b.width, " x ", b.height, " x ", b.channels);
    }
}

} // namespace

double maxAbsDifference(const ImageF& a, const ImageF& b) {
    requireSameShape(a, b, "images");
    double worst = 0.0;
    for (std::size_t i = 0; i < a.data.size(); ++i) {
        worst = std::max(worst, double(std::abs(a.data[i] - b.data[i])));
    }
    return worst;
}

double disagreement(const ImageF& a, const ImageF& b, float tolerance) {
    requireSameShape(a, b, "maps");
    if (a.data.empty()) {
        return 0.0;
    }
    std::size_t count = 0;
    for (std::size_t i = 0; i < a.data.size(); ++i) {
        count += std::abs(a.data[i] - b.data[i]) > tolerance ? 1 : 0;
    }
    return double(count) / double(a.data.size());
}

float hypothesisStep(const FocusRange& range, int hypotheses) {
    return hypotheses <= 1 ? 0.0f : (range.max - range.min) / float(hypotheses - 1);
}

BackendDifference compareRenders(const RenderResult& test, const RenderResult& reference,
                                 const FocusSettings& settings) {
    requireSameShape(test.colour, reference.colour, "novel views");
    requireSameShape(test.focusMap, reference.focusMap, "focus maps");
    const float step = hypothesisStep(reference.range, settings.hypotheses);
    BackendDifference difference;
    difference.maxAbsColour = maxAbsDifference(test.colour, reference.colour);
    difference.psnrDb = psnr(test.colour, reference.colour);
    difference.beyondOneStep = disagreement(test.focusMap, reference.focusMap, step * (1.0f + kStepSlack));
    difference.beyondThreeSteps = disagreement(test.focusMap, reference.focusMap, step * (3.0f + kStepSlack));
    return difference;
}

bool withinTolerance(const BackendDifference& difference, const BackendTolerance& tolerance) {
    return difference.beyondOneStep <= tolerance.maxBeyondOneStep &&
           difference.beyondThreeSteps <= tolerance.maxBeyondThreeSteps &&
           difference.psnrDb > tolerance.minPsnrDb;
}

} // namespace lf
