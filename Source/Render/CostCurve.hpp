#pragma once
// Choosing the focus from one pixel's dispersion curve (one value per hypothesis): the robustness
// steps of thesis Alg. 2 (saddle) and Alg. 3 (border), then argmin, on the stored curve. The GPU shader
// Shaders/include/cost_curve.glsl makes exactly the same choice in one streaming pass; keep them in step.
#include "Render/FocusSettings.hpp"

#include <span>

namespace lf {

// Alg. 2: a strict interior local minimum k is lowered by sensitivity × (|c_k − c_{k−1}| + |c_k − c_{k+1}|),
// so a steep narrow dip can beat a flat global minimum. (The thesis normalises by the curve's maximum and
// subtracts the normalised depth from the raw value; done consistently the maximum cancels.) Edits
// `costs` in place; neighbour tests read the original values.
void applySaddleDetection(std::span<float> costs, float sensitivity);

// Alg. 3: if the end of the curve with the lower value is below `threshold` and its first `checkCount`
// values differ step to step by at most `tolerance`, that end value becomes −1 so argmin picks it
// (a flat low tail is distant background that stays in focus to the range's end).
void applyBorderDetection(std::span<float> costs, int checkCount, float threshold, float tolerance);

// Index of the first minimum.
int argminIndex(std::span<const float> costs);

// The full choice: optional saddle and border steps, then argmin.
int chooseHypothesis(std::span<float> costs, const FocusSettings& settings);

} // namespace lf
