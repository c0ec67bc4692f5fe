#pragma once
// Depth warping for 3D displays (thesis §4.3.4, Eq. 4.17-4.19): every vertex is pulled along its ray from the
// camera so that its depth z becomes
//     z' = k·(z − focus) + focus                               (4.17)
//     x' = x·z'/z,  y' = y·z'/z                                (4.18, 4.19, in the camera's frame)
// The scene keeps its look from the camera (every point stays on its ray, so objects keep their relative
// size in the view) while its depth range shrinks by k about the focus distance, so a deep scene fits a
// display's comfortable parallax. (The thesis writes Eq. 4.18-4.19 in world coordinates, ending in
// "− cam"; the camera's offset must be added back, which in the camera's frame is nothing.)
// Depth is the distance in front of the camera along its view axis (−z of its glTF frame).
#include "Scene/Camera.hpp"
#include "Scene/SceneModel.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace lf::scene {

struct DepthWarp {
    double factor = 1.0; // k, in (0, 1]: 1 leaves the scene as it is
    double focus = 1.0;  // metres in front of the camera: the depth that stays put
};

// Throws lf::Error naming the value when k is not in (0, 1] or the focus is not positive.
void validate(const DepthWarp& warp);

// Eq. 4.17-4.19 for a point in the camera's frame. Points at or behind the camera plane stay where they are.
glm::vec3 warpCameraPoint(const glm::vec3& point, const DepthWarp& warp);

// The scene posed at `world` (one matrix per node) with every mesh vertex warped as seen from `camera`:
// each drawn (node, mesh) gets its own copy of the vertices in world space, the node matrices become the
// identity and animations are dropped (the warp bakes one pose). Normals keep their unwarped directions, so
// the shading looks as before. Draw the result with identityWorld(result).
Scene warpSceneDepth(const Scene& scene, const std::vector<glm::mat4>& world, const Camera& camera,
                     const DepthWarp& warp);

// One identity matrix per node of `scene`.
std::vector<glm::mat4> identityWorld(const Scene& scene);

} // namespace lf::scene
