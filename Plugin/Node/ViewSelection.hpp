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

// How far the rays of a rectangle reach: the depths (m in front of the plane) their points lie between (the
// focus range), how far (target px) beyond the rectangle the focus scan's taps and texels reach, and the
// captured aperture's band (view px, node_ray.glsl apertureBand).
struct RayReach {
    double nearDepth = 0.0;
    double farDepth = 0.0;
    float marginPixels = 0.0f;
    float band = 1.0f;
};

// Grid view indices (row * columns + column), ascending: the views of the cells the rays cross, and those the
// shaders slide a cell into where its own views did not see a ray's point (the captured aperture), so a
// streamed asset holds every view a resident one would read.
std::vector<int> viewsForRect(const GridMetadata& grid, const glm::mat4& clipToAsset,
                              const glm::vec3& cameraAsset, const ScreenRect& rect,
                              const ScreenRect& viewport, const RayReach& reach);

// The view matrix one frame ahead at constant motion: V · V_prev⁻¹ · V (the pose's change applied once more).
glm::mat4 extrapolateView(const glm::mat4& previous, const glm::mat4& current);

// The views of `next` not in `current`, both ascending.
std::vector<int> viewsNotIn(const std::vector<int>& next, const std::vector<int>& current);

} // namespace lf::node
