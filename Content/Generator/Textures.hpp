#pragma once
// Procedural textures for the generated scenes: deterministic (seeded), so every build writes the same
// bytes, and band-limited enough that 2x supersampled captures do not alias.
#include "Core/Image.hpp"

#include <glm/glm.hpp>

#include <cstdint>

namespace lf::content {

// Smooth multi-octave value noise between two colours.
ImageRGBA8 noiseTexture(int size, glm::vec3 dark, glm::vec3 light, int octaves, std::uint32_t seed);
// Bricks with mortar lines and per-brick tint.
ImageRGBA8 brickTexture(int size, glm::vec3 brick, glm::vec3 mortar, std::uint32_t seed);
// Wooden planks with grain.
ImageRGBA8 plankTexture(int size, glm::vec3 wood, std::uint32_t seed);
// A printed-page look: fine lines of "text" on paper, the fine detail the capture must keep.
ImageRGBA8 printTexture(int size, std::uint32_t seed);
// A colour checker of `cells` x `cells`.
ImageRGBA8 tileTexture(int size, int cells, glm::vec3 a, glm::vec3 b);

} // namespace lf::content
