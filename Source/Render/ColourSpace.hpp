#pragma once
// The colour spaces and distances of the dispersion (DESIGN §2). A distance is a weighted Chebyshev
// norm of a per-channel difference in the space the views were converted to once (CPU: per renderer;
// GPU: view_prepare.comp). Mirrors Shaders/include/colour_space.glsl and colour_distance.glsl.
#include "Render/FocusSettings.hpp"

#include <glm/glm.hpp>

#include <algorithm>

namespace lf {

// RGB -> YUV, BT.601 full range (JFIF): Y in [0, 1], U and V in [-0.5, 0.5].
inline glm::vec3 rgbToYuv(const glm::vec3& c) {
    return {0.299f * c.r + 0.587f * c.g + 0.114f * c.b, -0.168736f * c.r - 0.331264f * c.g + 0.5f * c.b,
            0.5f * c.r - 0.418688f * c.g - 0.081312f * c.b};
}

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

inline float colourDistance(const glm::vec3& delta, const glm::vec3& weights) {
    const glm::vec3 a = weights * glm::abs(delta);
    return std::max(a.x, std::max(a.y, a.z));
}

} // namespace lf
