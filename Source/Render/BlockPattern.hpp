#pragma once
// Tap offsets of the block-sampling patterns, in units of the block radius (DESIGN §2).
#include "Render/FocusSettings.hpp"

#include <glm/glm.hpp>

#include <span>

namespace lf {

inline constexpr glm::vec2 kPinwheelTaps[5] = {
    {0.0f, 0.0f}, {-1.0f, 0.5f}, {0.5f, 1.0f}, {1.0f, -0.5f}, {-0.5f, -1.0f}};

inline std::span<const glm::vec2> blockTaps(BlockPattern pattern) {
    return pattern == BlockPattern::Pinwheel5 ? std::span<const glm::vec2>(kPinwheelTaps, 5)
                                              : std::span<const glm::vec2>(kPinwheelTaps, 1);
}

} // namespace lf
