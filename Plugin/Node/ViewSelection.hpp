#pragma once
// Which grid views a frame needs: the rays through a proxy's screen rectangle meet the camera plane in a
// region whose cells' corners are the views they blend. For a plane the hit point is a projective map of the
// pixel, so when every corner ray heads into the scene (direction z < 0) the hits of the rectangle lie in the
// bounding box of its corners' hits; otherwise every view may be needed (or none, when no ray enters).
#include "Core/Grid.hpp"
#include "Node/CameraMath.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace lf::node {

// Grid view indices (row * columns + column), ascending.
std::vector<int> viewsForRect(const GridMetadata& grid, const glm::mat4& clipToAsset,
                              const glm::vec3& cameraAsset, const ScreenRect& rect,
                              const ScreenRect& viewport);

// The view matrix one frame ahead at constant motion: V · V_prev⁻¹ · V (the pose's change applied once more).
glm::mat4 extrapolateView(const glm::mat4& previous, const glm::mat4& current);

// The views of `next` not in `current`, both ascending.
std::vector<int> viewsNotIn(const std::vector<int>& next, const std::vector<int>& current);

} // namespace lf::node
