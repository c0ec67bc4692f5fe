#pragma once
// Typed configuration of the focus-map method (DESIGN §2). Defaults are the measured best; see
// docs/method.md for what each option does and docs/benchmarks.md for the measurements.
#include "Core/Grid.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lf {

// How the focus of each output pixel is chosen.
enum class FocusMethod {
    PerPixel, // per-pixel focus scan (the method)
    Blend,    // fixed focus for every pixel: `fixedFocus`, default disparity 0
    Global,   // best single focus: the hypothesis with the lowest dispersion summed over the image
};

enum class BlockPattern {
    Single,    // one tap at the pixel
    Pinwheel5, // (0,0), (−1,+½), (+½,+1), (+1,−½), (−½,−1) × blockRadius
};

// How the hypotheses of one pixel are visited (DESIGN §2, thesis §3.5). Every scan returns the
// disparity of the lowest dispersion it visited; they differ in which hypotheses they visit
// (docs/method.md "Scan variants" defines each).
enum class ScanMethod {
    BruteForce,        // all N hypotheses
    EarlyTermination,  // brute force, stops after `earlyTerminationSteps` visits without a new best
    VariableStep,      // step back to 1 after a new best, doubled (up to 4) after a miss
    VariableStepEarly, // variable step with early termination
    Random,            // a per-texel pseudo-random permutation, with early termination
    TopDown,           // ends and midpoints of the whole range, then bisection around the best
    Hierarchical,      // 5 samples, then 4 around the best with the step halved, down to 1
    GradientDescent,   // descent in each of `gradientStarts` parts of the range, best of all
    Pyramid,           // coarse scan on a 2x down-sampled blurred level, then a narrow full-res scan
};

// Dispersion of the views' colours at one hypothesis (DESIGN §2).
enum class DispersionMetric {
    Variance,               // Welford variance of the colour distance (thesis Alg. 6, a true variance)
    TotalRange,             // max - min of the samples' distances from the origin (the thesis' RANGE)
    ElementRange,           // per-channel max - min, then the colour distance of that span
    MeanAbsoluteDifference, // mean colour distance over all pairs of samples
};

// Colour distance applied to a per-channel difference (views converted once, on upload).
enum class ColourDistance {
    ChebyshevRgb, // max(|dR|, |dG|, |dB|)
    ChebyshevYuv, // max(|dY|, |dU|, |dV|)
    LumaOnly,     // |dY|
    WeightedYuv,  // max(w |dY|, |dU|, |dV|), w = `lumaWeight`
};

// What a sample shifted outside its view reads (DESIGN §2).
enum class EdgeSampling {
    Clamp,     // the edge texel
    Mirror,    // reflected back into the image
    Blend,     // drops out of the dispersion and the blend; the remaining views are renormalised
    Alternate, // alternates between the edge texel and its inner neighbour
};

// How synthesis reads the views at the shifted, fractional positions of the chosen focus (docs/method.md
// "Synthesis"; the scan always reads them with the linear filter).
enum class Resampling {
    Bilinear,   // the texture unit's linear filter (4 texels): low-passes a view read between its texels
    CatmullRom, // Catmull-Rom cubic (16 texels): keeps the views' detail
};

// Filters applied to the focus map, in order.
enum class MapFilter {
    Median,                    // 3 x 3 median
    Kuwahara,                  // Kuwahara: mean of the least-variant of four quadrants
    SymmetricNearestNeighbour, // SNN: mean of the closer of each symmetric neighbour pair
    WeightedMedian, // 5 x 5 median weighted by colour similarity to the centre (guided by the views)
};

// Depth-of-field post-effect driven by the focus map (thesis Alg. 5).
// A pixel whose map disparity d has |d - focusDisparity| <= range stays sharp; beyond that its blur
// kernel grows linearly with the defocus, reaching maxKernelRadius taps per side at the largest defocus
// of the render's focus range. Each tap averages two texels, so the blur spans 2 x taps px per side.
struct DepthOfField {
    bool enabled = false;
    float focusDisparity = 0.0f; // disparity that stays sharp
    float range = 1.0f;          // |d - focus| within this stays sharp (px of disparity)
    int maxKernelRadius = 8;     // taps per side at the largest defocus, 0..32
    bool operator==(const DepthOfField&) const = default;
};

constexpr std::size_t kMaxMapFilters = 8;
constexpr int kMaxDepthOfFieldRadius = 32;
// Bounds that validate() enforces and the command line declares its options with (written once).
constexpr int kMinHypotheses = 2;
constexpr int kMaxHypotheses = 256;
constexpr float kMaxBlockRadius = 64.0f; // px
constexpr float kMaxLumaWeight = 16.0f;
constexpr float kMaxOcclusionPenalty = 16.0f;
constexpr float kMaxSigma = 16.0f;       // tapSigma, guideSigma, blendSigma
constexpr float kMinGuideSigma = 0.001f; // guideSigma divides

struct FocusSettings {
    FocusMethod method = FocusMethod::PerPixel;
    // N evenly spaced disparities, end points included. 16, not the thesis' 32: with sub-step refinement the
    // parabola restores the resolution the coarser grid gives up; at stride 4 16 beat 32 on both datasets in
    // 0.71-0.77x the GPU time (docs/benchmarks.md, issue 13 must-show 2; cotton at stride 8: -0.06 dB).
    int hypotheses = 16;
    // Scan range. Unset: the asset's range if it has one, else the automatic range (Alg. 4).
    std::optional<FocusRange> range;
    bool autoRange = false;  // force the automatic range even when the asset has one
    float fixedFocus = 0.0f; // disparity used by FocusMethod::Blend
    int dispersionViews = 4; // 4 or 16 nearest views measured for dispersion
    BlockPattern block = BlockPattern::Pinwheel5;
    float blockRadius = 0.0f;     // px at native resolution; 0 = automatic (see blockRadiusFor)
    bool saddleDetection = false; // Alg. 2
    // 0.25, not the thesis' 1: at 1 a noise dip on a real curve beats the true, broader minimum
    // (docs/benchmarks.md, issue 13 must-show 6: -0.26 dB on Lego Knights at stride 8; 0.25: +0.01 dB).
    float saddleSensitivity = 0.25f;
    bool borderDetection = false; // Alg. 3
    int borderCheckCount = 3;     // checkNum
    // Border detection, relative to each curve's contrast (highest − lowest cost): the end at most
    // borderThreshold·contrast above the minimum, with steps of at most borderTolerance·contrast in its tail.
    // 1 %: at 5 % the end also won where the minimum lies in a wide, shallow basin near it (-0.76 dB on
    // cotton at stride 8; 1 %: -0.07 dB), while a flat distant tail still steps by far less than 1 %.
    float borderThreshold = 0.01f;
    float borderTolerance = 0.01f;
    ScanMethod scan = ScanMethod::Pyramid; // measured: docs/benchmarks.md "Focus options (lavapipe)"
    DispersionMetric dispersion = DispersionMetric::Variance;
    ColourDistance colourDistance = ColourDistance::ChebyshevRgb;
    float lumaWeight = 0.25f;                       // w of ColourDistance::WeightedYuv
    EdgeSampling edges = EdgeSampling::Blend;       // measured with the scan above
    Resampling resampling = Resampling::CatmullRom; // measured: docs/benchmarks.md "Issue 13"
    int earlyTerminationSteps = 3;                  // rising steps that end an early-terminating scan
    int gradientStarts = 4;                         // starts of ScanMethod::GradientDescent
    int pyramidRefineSteps = 4;                     // ± full-resolution hypotheses around the coarse optimum
    // Sub-step refinement: the chosen hypothesis moves to the vertex of the parabola through its cost and
    // its neighbours' (within half a step), so the focus is continuous rather than on the hypothesis grid.
    // On by default: measured in docs/benchmarks.md "Issue 13".
    bool subStep = true;
    // Occlusion-aware dispersion: each hypothesis is also costed over each leave-one-quadrant-out subset of
    // the views (for four views, each triple); a subset wins where its cost times the penalty is lower.
    bool occlusionDispersion = false;
    float occlusionPenalty = 1.5f; // >= 1: how much better a subset must agree than all the views
    // Edge-aware aggregation: tap t of the block counts exp(-d / tapSigma), d the colour distance of its
    // mean from the centre tap's; 0 = every tap counts the same. Default 0.1: measured as subStep.
    float tapSigma = 0.1f;
    // The weighted median filter: a neighbour counts exp(-d / guideSigma), d the Chebyshev distance of its
    // guide colour (the views' consensus at the scanned focus) from the centre's.
    float guideSigma = 0.05f;
    // Occlusion-aware blending: each view's bilinear weight is also multiplied by exp(-(d / blendSigma)²), d
    // its colour distance from the views' consensus (iteratively reweighted means); 0 = plain bilinear.
    float blendSigma = 0.0f;
    // Focus-map filters, applied in order (docs/method.md: windows and radii). Default: two 3 x 3 medians
    // (measured as subStep).
    std::vector<MapFilter> filters{MapFilter::Median, MapFilter::Median};
    DepthOfField depthOfField;
    int mapDivisor = 1; // focus map resolution = output / mapDivisor: 1, 2, 4 or 8
    // Compared by the node to keep its compiled focus pipelines when only other settings change.
    bool operator==(const FocusSettings&) const = default;
};

// The automatic block radius: linear in the pixel count as the thesis measured (2.5 px at 1920 x 1080,
// 10 px at 4K), but at least 3 px, the best measured on 256² and 512² grids (docs/benchmarks.md).
float blockRadiusFor(const FocusSettings& settings, int nativeWidth, int nativeHeight);

// The range a scan uses: explicit, else the asset's, else nullopt (caller runs the automatic range).
std::optional<FocusRange> configuredRange(const FocusSettings& settings, const GridMetadata& grid);

// Disparity of hypothesis k of n over the range, end points included.
inline float hypothesisDisparity(const FocusRange& range, int k, int n) {
    return n <= 1 ? 0.5f * (range.min + range.max)
                  : range.min + (range.max - range.min) * float(k) / float(n - 1);
}

// Checks the settings and names the first bad field ("hypotheses must be 2..256, got 0").
void validate(const FocusSettings& settings);

} // namespace lf
