#pragma once
// Ghosting on a multi-view display (thesis Eq. 4.14) and the focus-map autofocus built on it.
//
// Eq. 4.14: a point at depth d with the zero-parallax plane at f is drawn Δc·(1/f − 1/d)/(2·tan(fovx/2))·resx
// px apart in neighbouring views (Δc their spacing in metres); ≥ 1 px is visible (plenoptic sampling). With
// d(z) = Δx·fx/z − d0 and fx = W/(2 tan(fovx/2)) that is, exactly, |d_p − d_f|·Δc/Δx·resx/W: the disparity
// difference times the neighbour spacing in grid columns times the tile px per native px. So the ghost width
// needs no metric calibration; `pixelsPerDisparity` = Δc (columns) · tile px per native px.
//
// The focus-map method (ours, issue 14): the zero-parallax disparity that minimises the ghosting summed over
// the focus map, Σ w_p · ghost_p, evaluated at the scan's hypotheses over the map's histogram; w_p is 1, or a
// Gaussian of the distance to the image centre (σ = ¼ of the diagonal) when centre-weighted. That is the
// (weighted) median of the map, so a plane covering most of the image is chosen however far the rest is.
// (Counting only the visible part, max(0, ghost − 1 px), was tried: with few px of ghost per disparity it is
// flat over a wide span and drifts away from the dominant plane towards the outliers.)
#include "Core/Grid.hpp"
#include "Core/Image.hpp"

#include <vector>

namespace lf::display {

inline float ghostWidth(float disparity, float zeroParallax, float pixelsPerDisparity) {
    const float difference = disparity - zeroParallax;
    return (difference < 0.0f ? -difference : difference) * pixelsPerDisparity;
}

struct GhostStatistics {
    float median = 0.0f; // ghost width over the map's finite texels, tile px
    float p90 = 0.0f;
    float max = 0.0f;
    float visibleFraction = 0.0f; // of texels with ghost ≥ 1 px
};
GhostStatistics ghostStatistics(const ImageF& focusMap, float zeroParallax, float pixelsPerDisparity);

struct GhostFocusOptions {
    bool centreWeighted = false;
    int histogramBins = 512;
};

struct FocusChoice {
    float focus = 0.0f; // the chosen disparity (one of the hypotheses)
    int index = 0;      // its hypothesis
    std::vector<float> hypotheses;
    std::vector<double> costs; // per hypothesis: the method's cost (lower is better)
};

// Evenly spaced hypotheses over `range`, end points included (the renderer's hypothesisDisparity).
std::vector<float> focusHypotheses(const FocusRange& range, int count);

FocusChoice ghostFocus(const ImageF& focusMap, const std::vector<float>& hypotheses, float pixelsPerDisparity,
                       const GhostFocusOptions& options = {});

} // namespace lf::display
