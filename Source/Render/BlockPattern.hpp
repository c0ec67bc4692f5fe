#pragma once
// Tap offsets of the block-sampling patterns, in units of the block radius (DESIGN §2).
// The taps are lf_shared.h's, the ones the shaders use.
#include "Render/FocusSettings.hpp"
#include "lf_shared.h"

#include <glm/glm.hpp>

#include <span>

namespace lf {

inline std::span<const glm::vec2> blockTaps(BlockPattern pattern) {
    return std::span<const glm::vec2>(shader::kPinwheelTaps,
                                      pattern == BlockPattern::Pinwheel5 ? LF_PINWHEEL_TAP_COUNT : 1);
}

} // namespace lf
