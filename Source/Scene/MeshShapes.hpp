#pragma once
// Simple triangle meshes for generated content and tests, counter-clockwise front faces (glTF).
#include "Scene/SceneModel.hpp"

#include <vector>

namespace lf::scene {

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
};

// A w x h rectangle in the z = 0 plane facing +Z, centred on the origin; uv spans [0, uvScale].
MeshData quad(float width, float height, glm::vec2 uvScale = glm::vec2(1.0f));
// An axis-aligned box centred on the origin with outward faces, each face's uv spanning [0, uvScale].
MeshData box(glm::vec3 size, glm::vec2 uvScale = glm::vec2(1.0f));
// A box seen from inside (faces point inwards): a room.
MeshData room(glm::vec3 size, glm::vec2 uvScale = glm::vec2(1.0f));
// A UV sphere.
MeshData sphere(float radius, int segments, int rings);

} // namespace lf::scene
