#pragma once
// The depth-of-field focus point of thesis Alg. 12: the focused pixels of the focus map (ghost < 1 px at the
// zero-parallax plane) are thresholded into a mask, the mask is median filtered (3 x 3), and of its pixels
// the one closest to their mean position is the focus point (the mean itself may lie outside a concave
// region). The renderer's depth of field (Alg. 5) is then focused on the map's disparity there.
#include "Core/Image.hpp"

#include <optional>

namespace lf::display {

struct FocusPoint {
    int x = 0; // focus-map texel
    int y = 0;
    float disparity = 0.0f; // the map's value there
};

// nullopt when no texel is in focus. `tolerance`: |d − zeroParallax| below which a texel counts as focused.
std::optional<FocusPoint> depthOfFieldFocusPoint(const ImageF& focusMap, float zeroParallax, float tolerance);

} // namespace lf::display
