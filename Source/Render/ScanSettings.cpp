#include "Render/ScanSettings.hpp"

#include "Render/BlockPattern.hpp"
#include "Render/ColourSpace.hpp"

namespace lf {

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
    c.flags =
        (settings.saddleDetection ? LF_FLAG_SADDLE : 0u) | (settings.borderDetection ? LF_FLAG_BORDER : 0u);
    c.saddleSensitivity = settings.saddleSensitivity;
    c.borderThreshold = settings.borderThreshold;
    c.borderTolerance = settings.borderTolerance;
    c.borderCheckCount = settings.borderCheckCount;
    c.earlySteps = settings.earlyTerminationSteps;
    c.gradientStarts = settings.gradientStarts;
    c.refineSteps = settings.pyramidRefineSteps;
    return c;
}

} // namespace lf
