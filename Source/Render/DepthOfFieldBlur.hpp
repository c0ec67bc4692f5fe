#pragma once
// Depth of field from the focus map (thesis Alg. 5), CPU reference; the GPU pass is
// Shaders/depth_of_field.comp. Two separable passes, x then y. A pixel of map disparity d gets
//   taps = min(maxTaps, floor(max(0, |d - focus| - range) * tapsPerDefocus + 0.5))
// and its colour becomes ((taps + 1) c(p) + sum_{i < taps} (taps - i) (t(p + o_i) + t(p - o_i))) / (taps +
// 1)^2 with o_i = (2i + 1.5) px along the pass axis and t the mean of the two texels at 2i + 1 and 2i + 2
// (Alg. 5's half-pixel offsets, which a GPU's bilinear filter reads as one fetch). taps = 0 leaves the
// pixel exactly as it was. Borders are clamped.
#include "Core/Image.hpp"
#include "Render/FocusSettings.hpp"

namespace lf {

// The per-render constants of the blur: the settings plus the scale that makes the largest defocus of
// the render's focus range reach maxTaps.
struct DefocusKernel {
    float focus = 0.0f;
    float range = 0.0f;
    float tapsPerDefocus = 0.0f; // 0 when no disparity of the range lies outside the sharp band
    int maxTaps = 0;
};

DefocusKernel defocusKernel(const DepthOfField& settings, const FocusRange& range);

// Taps per side of the blur at disparity d.
int defocusTaps(const DefocusKernel& kernel, float disparity);

// The blurred RGBA image (alpha copied); `focusMap` may be smaller than `colour` (sampled bilinearly,
// as synthesis reads it).
ImageF applyDepthOfField(const ImageF& colour, const ImageF& focusMap, const DefocusKernel& kernel);

} // namespace lf
