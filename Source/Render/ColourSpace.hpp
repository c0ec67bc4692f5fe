#pragma once
// The colour spaces and distances of the dispersion (DESIGN §2). A distance is a weighted Chebyshev
// norm of a per-channel difference in the space the views were converted to once (CPU: per renderer;
// GPU: view_prepare.comp). The conversion and the distance are the shaders' own source
// (Shaders/include/colour_space.h, colour_distance.h); this adds the settings that choose them.
#include "Render/FocusSettings.hpp"
#include "lf_shared.h"

#include "colour_distance.h"
#include "colour_space.h"

#include <glm/glm.hpp>

namespace lf {

// RGB -> YUV, BT.601 full range (JFIF): Y in [0, 1], U and V in [-0.5, 0.5].
using shader::rgbToYuv;
// max_c(w_c · |Δ_c|).
using shader::colourDistance;

// Whether the distance measures YUV (the views are converted) or RGB.
inline bool usesYuv(ColourDistance distance) {
    return distance != ColourDistance::ChebyshevRgb;
}

// Per-channel weights w of the distance max_c(w_c · |Δ_c|): Chebyshev (1, 1, 1), Y only (1, 0, 0),
// weighted YUV (lumaWeight, 1, 1).
inline glm::vec3 distanceWeights(ColourDistance distance, float lumaWeight) {
    switch (distance) {
    case ColourDistance::LumaOnly:
        return {1.0f, 0.0f, 0.0f};
    case ColourDistance::WeightedYuv:
        return {lumaWeight, 1.0f, 1.0f};
    case ColourDistance::ChebyshevRgb:
    case ColourDistance::ChebyshevYuv:
        break;
    }
    return {1.0f, 1.0f, 1.0f};
}

} // namespace lf
