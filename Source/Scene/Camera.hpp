#pragma once
// A pinhole camera in glTF conventions (looks along its local -Z, +Y up, metres) and its Vulkan matrices
// (clip y down, depth 0..1).
#include "Scene/SceneModel.hpp"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace lf::scene {

struct Camera {
    glm::mat4 cameraToWorld{1.0f}; // rigid: rotation and translation only
    float yfov = 0.7f;             // vertical field of view, radians
    float znear = 0.05f;
    float zfar = 500.0f;
    // An off-axis (sheared) frustum, as a multi-view display's cameras have (Display/DisplayRig.hpp): the
    // frustum's centre line moves by −frustumShift·d along the camera's X at distance d (P20 −= P00·shift).
    float frustumShift = 0.0f;

    glm::vec3 position() const { return glm::vec3(cameraToWorld[3]); }
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
};

// A camera looking from `eye` at `target` with +Y up.
Camera lookAt(const glm::vec3& eye, const glm::vec3& target, float yfov);

// The camera node named `name` (default: the first camera node); throws naming the scene file.
int findCameraNode(const Scene& scene, const std::optional<std::string>& name);

// The camera of `node` (which must carry one) at the world matrices `world`; scale is removed.
Camera cameraOfNode(const Scene& scene, int node, const std::vector<glm::mat4>& world);

// Eq. 3.9: tan(fv/2) / tan(fh/2) = lv / lh.
float verticalFov(float horizontalFov, float width, float height);
float horizontalFov(float verticalFov, float width, float height);

} // namespace lf::scene
