#pragma once
// One call from a light field to what a display shows (issue 14 items 1-3): the display's views rendered by
// the per-pixel renderer, the zero-parallax plane given or chosen by an autofocus method, optionally the
// renderer's depth of field focused on Alg. 12's point as a pre-filter, the quilt, and the interleaved
// panel image of a calibration. `lightfield quilt` is a thin shell around it.
#include "Display/Autofocus.hpp"
#include "Display/Calibration.hpp"
#include "Display/DisplayViews.hpp"
#include "Display/FocusPoint.hpp"
#include "Display/GpuInterleave.hpp"

#include <optional>
#include <vector>

namespace lf::display {

struct QuiltRequest {
    QuiltLayout layout;
    DisplayCameraSettings cameras;
    TileFit fit = TileFit::Letterbox;
    FocusSettings rendering; // the per-pixel renderer's settings for every view
    // The zero-parallax disparity; when empty the first of `autofocus` chooses it.
    std::optional<float> zeroParallax;
    // Autofocus methods to run (the first decides; the rest are measured for comparison).
    std::vector<AutofocusMethod> autofocus{AutofocusMethod::Ghost};
    int autofocusHypotheses = 32;
    int autofocusRepeats = 1; // each method runs this often, taking turns; its time is the median
    std::optional<FocusRange> autofocusRange; // default: the renderer's range
    DifferenceOfGaussians dog;
    // Needed by the edge-energy method and for the panel image.
    std::optional<Calibration> calibration;
    bool interleaveResult = false; // make the panel image of the final quilt (needs `calibration`)
    bool depthOfField = false;     // Alg. 12 + the renderer's depth of field, then the views again
    int depthOfFieldTaps = 8;      // DepthOfField::maxKernelRadius of that pre-filter
};

struct QuiltProduct {
    ImageRGBA8 quilt;
    std::optional<ImageRGBA8> panel; // interleaved, when asked
    float zeroParallax = 0.0f;
    std::vector<std::pair<AutofocusMethod, AutofocusResult>> autofocus; // in the request's order
    GhostStatistics ghost; // at the chosen plane, over the centre's focus map
    float ghostPixelsPerDisparity = 0.0f;
    std::optional<FocusPoint> depthOfFieldPoint;
    std::vector<DisplayView> views;
    FocusRange range;          // the renderer's scan range
    double renderMs = 0.0;     // the renderer's own time over every view (both passes with DoF)
    double interleaveMs = 0.0; // the panel image's interleave
};

// `interleaver` runs the interleaves on the GPU; null: the CPU reference.
QuiltProduct makeQuilt(Renderer& renderer, const GridMetadata& grid, const QuiltRequest& request,
                       GpuInterleave* interleaver = nullptr, const ProgressCallback& progress = {});

} // namespace lf::display
