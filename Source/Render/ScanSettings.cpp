#include "Render/ScanSettings.hpp"

#include "Render/BlockPattern.hpp"
#include "Render/ColourSpace.hpp"

#include <algorithm>

namespace lf {

bool needsGuide(const FocusSettings& settings) {
    return std::find(settings.filters.begin(), settings.filters.end(), MapFilter::WeightedMedian) !=
           settings.filters.end();
}

std::array<int, LF_MAX_VIEWS> viewSides(std::span<const WeightedView> views) {
    // The dispersion views are the 2 x 2 (or 4 x 4) block around the novel position's cell, row by row:
    // split in the middle, whatever clamping at the grid's border did to its outer columns or rows.
    std::array<int, LF_MAX_VIEWS> sides{};
    const int width = views.size() == 16 ? 4 : 2;
    for (std::size_t i = 0; i < views.size() && i < sides.size(); ++i) {
        const int column = int(i) % width;
        const int row = int(i) / width;
        sides[i] = (2 * column >= width ? LF_SIDE_RIGHT : 0) | (2 * row >= width ? LF_SIDE_BOTTOM : 0);
    }
    return sides;
}

shader::ScanConstants scanConstants(const FocusSettings& settings, const FocusRange& range, int nativeWidth,
                                    int nativeHeight, int viewCount) {
    shader::ScanConstants c{};
    c.distance = glm::vec4(distanceWeights(settings.colourDistance, settings.lumaWeight), 0.0f);
    c.levelSize = glm::vec2(float(nativeWidth), float(nativeHeight));
    c.rangeMin = range.min;
    c.rangeMax = range.max;
    c.hypotheses = settings.hypotheses;
    c.radius = blockRadiusFor(settings, nativeWidth, nativeHeight);
    c.tapCount = int(blockTaps(settings.block).size());
    c.viewCount = viewCount;
    c.flags = (settings.saddleDetection ? LF_FLAG_SADDLE : 0u) |
              (settings.borderDetection ? LF_FLAG_BORDER : 0u) | (settings.subStep ? LF_FLAG_SUB_STEP : 0u) |
              (needsGuide(settings) ? LF_FLAG_GUIDE : 0u);
    c.saddleSensitivity = settings.saddleSensitivity;
    c.borderThreshold = settings.borderThreshold;
    c.borderTolerance = settings.borderTolerance;
    c.borderCheckCount = settings.borderCheckCount;
    c.earlySteps = settings.earlyTerminationSteps;
    c.gradientStarts = settings.gradientStarts;
    c.refineSteps = settings.pyramidRefineSteps;
    c.occlusionPenalty = settings.occlusionPenalty;
    c.tapSigma = settings.tapSigma;
    return c;
}

} // namespace lf
