#include "Render/FocusSettings.hpp"

#include "Core/Error.hpp"
#include "Render/FocusOptionNames.hpp"
#include "Render/ShaderEnumChecks.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

float blockRadiusFor(const FocusSettings& settings, int nativeWidth, int nativeHeight) {
    if (settings.block == BlockPattern::Single) {
        return 0.0f;
    }
    if (settings.blockRadius > 0.0f) {
        return settings.blockRadius;
    }
    const float pixels = float(nativeWidth) * float(nativeHeight);
    return std::max(3.0f, 2.5f * pixels / (1920.0f * 1080.0f));
}

std::optional<FocusRange> configuredRange(const FocusSettings& settings, const GridMetadata& grid) {
    if (settings.range) {
        return settings.range;
    }
    if (settings.autoRange) {
        return std::nullopt;
    }
    return grid.focusRange;
}

void validate(const FocusSettings& s) {
    if (s.hypotheses < kMinHypotheses || s.hypotheses > kMaxHypotheses) {
        fail(Errc::InvalidArgument, "hypotheses must be ", kMinHypotheses, "..", kMaxHypotheses, ", got ",
             s.hypotheses);
    }
    if (s.dispersionViews != 4 && s.dispersionViews != 16) {
        fail(Errc::InvalidArgument, "dispersion views must be 4 or 16, got ", s.dispersionViews);
    }
    if (s.mapDivisor != 1 && s.mapDivisor != 2 && s.mapDivisor != 4 && s.mapDivisor != 8) {
        fail(Errc::InvalidArgument, "focus map divisor must be 1, 2, 4 or 8, got ", s.mapDivisor);
    }
    if (s.filters.size() > kMaxMapFilters) {
        fail(Errc::InvalidArgument, "at most ", kMaxMapFilters, " focus-map filters, got ", s.filters.size());
    }
    if (s.depthOfField.enabled) {
        const DepthOfField& dof = s.depthOfField;
        if (!(dof.range >= 0.0f) || !std::isfinite(dof.range) || !std::isfinite(dof.focusDisparity)) {
            fail(Errc::InvalidArgument, "depth of field needs a finite focus and a range >= 0, got focus ",
                 dof.focusDisparity, ", range ", dof.range);
        }
        if (dof.maxKernelRadius < 0 || dof.maxKernelRadius > kMaxDepthOfFieldRadius) {
            fail(Errc::InvalidArgument, "depth-of-field kernel radius must be 0..", kMaxDepthOfFieldRadius,
                 ", got ", dof.maxKernelRadius);
        }
    }
    if (s.blockRadius < 0.0f || s.blockRadius > kMaxBlockRadius) {
        fail(Errc::InvalidArgument, "block radius must be 0..", kMaxBlockRadius, " px, got ", s.blockRadius);
    }
    if (s.range && !(s.range->min < s.range->max)) {
        fail(Errc::InvalidArgument, "focus range must have min < max, got ", s.range->min, "..",
             s.range->max);
    }
    if (s.borderCheckCount < 2 || s.borderCheckCount > s.hypotheses) {
        fail(Errc::InvalidArgument, "border check count must be 2..hypotheses, got ", s.borderCheckCount);
    }
    if (s.earlyTerminationSteps < 1 || s.earlyTerminationSteps > s.hypotheses) {
        fail(Errc::InvalidArgument, "early termination steps must be 1..hypotheses, got ",
             s.earlyTerminationSteps);
    }
    if (s.gradientStarts < 1 || s.gradientStarts > s.hypotheses) {
        fail(Errc::InvalidArgument, "gradient descent starts must be 1..hypotheses, got ", s.gradientStarts);
    }
    if (s.pyramidRefineSteps < 0 || s.pyramidRefineSteps > s.hypotheses) {
        fail(Errc::InvalidArgument, "pyramid refine steps must be 0..hypotheses, got ", s.pyramidRefineSteps);
    }
    if (!(s.lumaWeight >= 0.0f && s.lumaWeight <= kMaxLumaWeight)) {
        fail(Errc::InvalidArgument, "luma weight must be 0..", kMaxLumaWeight, ", got ", s.lumaWeight);
    }
    if (!(s.occlusionPenalty >= 1.0f && s.occlusionPenalty <= kMaxOcclusionPenalty)) {
        fail(Errc::InvalidArgument, "occlusion penalty must be 1..", kMaxOcclusionPenalty, ", got ",
             s.occlusionPenalty);
    }
    if (!(s.tapSigma >= 0.0f && s.tapSigma <= kMaxSigma)) {
        fail(Errc::InvalidArgument, "tap sigma must be 0..", kMaxSigma, ", got ", s.tapSigma);
    }
    if (!(s.guideSigma >= kMinGuideSigma && s.guideSigma <= kMaxSigma)) {
        fail(Errc::InvalidArgument, "guide sigma must be ", kMinGuideSigma, "..", kMaxSigma, ", got ",
             s.guideSigma);
    }
    if (!(s.blendSigma >= 0.0f && s.blendSigma <= kMaxSigma)) {
        fail(Errc::InvalidArgument, "blend sigma must be 0..", kMaxSigma, ", got ", s.blendSigma);
    }
    // Saddle and border detection edit a whole cost curve: only the scans that cost every hypothesis
    // (brute force, and the pyramid's coarse pass) have one.
    const bool wholeCurve = s.scan == ScanMethod::BruteForce || s.scan == ScanMethod::Pyramid;
    if ((s.saddleDetection || s.borderDetection) && !wholeCurve) {
        fail(Errc::InvalidArgument,
             "saddle and border detection need the brute or pyramid scan (a whole cost curve), got scan ",
             optionName(s.scan));
    }
}

} // namespace lf
