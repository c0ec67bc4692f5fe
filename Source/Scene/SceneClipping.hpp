#pragma once
// A scene's geometry cut to a convex volume: every mesh node is flattened into world space at the given node
// matrices and its triangles are clipped (Sutherland-Hodgman) against planes, so the rasteriser draws only
// what lies inside. The ground truth of a light field placement is its captured scene clipped to the proxy's
// volume: behind the window's plane, or inside the box.
#include "Scene/SceneModel.hpp"

#include <span>
#include <vector>

namespace lf::scene {

// A plane a·x + b·y + c·z + d = 0 as (a, b, c, d); the side where a·x + b·y + c·z + d >= 0 is kept.
using ClipPlane = glm::vec4;

// The scene's meshes at the world matrices `world` (SceneAnimation), in world coordinates, with the parts
// outside any plane removed. Materials, textures and images are kept; every mesh node becomes a root node
// with the identity transform; cameras, animations and light field placements are left out.
Scene clipScene(const Scene& scene, const std::vector<glm::mat4>& world, std::span<const ClipPlane> planes);

// `plane`, given in a frame that `frameToWorld` (rigid) maps into the world, in world coordinates.
ClipPlane transformPlane(const ClipPlane& plane, const glm::mat4& frameToWorld);

} // namespace lf::scene
