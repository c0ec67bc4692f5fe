#pragma once
// Reading glTF accessors into plain arrays, bounds-checked against their buffer views and buffers.
// Internal to the loader; errors name the accessor ("accessors[4]") and the caller adds the file.
#include <tiny_gltf.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lf::scene::gltf {

// Float vectors of `components` (1..4) per element; normalised integer types are converted to [0, 1] or
// [-1, 1]. Missing components are 0 (w of a vec4 from a vec3 accessor is 1).
std::vector<glm::vec4> readFloats(const tinygltf::Model& model, int accessor, int components,
                                  const std::string& usage);
// Unsigned integer indices (UNSIGNED_BYTE, UNSIGNED_SHORT, UNSIGNED_INT).
std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessor, const std::string& usage);

} // namespace lf::scene::gltf
