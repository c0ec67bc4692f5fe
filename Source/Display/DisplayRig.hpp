#pragma once
// The display camera model of DESIGN §7 for a 3D scene's camera (a host rendering straight into a quilt): N
// cameras on the host camera's horizontal axis, all looking its way (no toe-in); camera i at the angle
// a_i = (i/(N−1) − ½)·cone seen from the zero-parallax plane at distance f, i.e. offset x_i = f·tan(a_i), its
// frustum sheared by the opposite amount so the plane's window is common to every camera: points on the plane
// show no parallax, as on the physical screen. Camera 0 is the leftmost. glTF/Vulkan conventions: cameras
// look along their local −Z, clip space x = P00·x + P20·z, w = −z.
#include <glm/glm.hpp>

#include <vector>

namespace lf::display {

struct RigCamera {
    glm::mat4 cameraToWorld{1.0f}; // the host camera moved by `offset` along its own +X
    float offset = 0.0f;           // x_i, metres (scene units)
};

// Throws lf::Error naming the value for a count outside 1..100, a cone outside (0, 180) degrees or a
// focus distance that is not positive.
std::vector<RigCamera> displayRig(const glm::mat4& cameraToWorld, float focusDistance, double viewConeDegrees,
                                  int count);

// `projection` (any symmetric perspective) sheared for a camera `offset` along X from the rig's centre so
// that the plane at `focusDistance` maps where the centre camera maps it: P20 −= P00·offset/f.
glm::mat4 shearedProjection(const glm::mat4& projection, float offset, float focusDistance);

} // namespace lf::display
