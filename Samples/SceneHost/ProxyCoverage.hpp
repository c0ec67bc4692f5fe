#pragma once
// Which pixels a light field placement covers, analytically: the rays of the host camera that meet its proxy
// (the window quad from its front, or the box) as the node draws it (DrawnPlacement), and where along the
// ray they enter and leave it. The in-scene evaluation scores only these pixels (DESIGN §3).
#include "LightFieldPass.hpp"
#include "Scene/Camera.hpp"

#include <glm/glm.hpp>

namespace lf::host {

// A ray of the host camera through a (sub)pixel: origin and direction in world space, the direction scaled so
// that its component along the camera's -Z axis is 1, so the ray parameter is the view depth.
struct PixelRay {
    glm::dvec3 origin;
    glm::dvec3 direction;
};
PixelRay pixelRay(const scene::Camera& camera, double aspect, double x, double y, int width, int height);

struct ProxyHit {
    bool hit = false;
    double enter = 0.0;     // view depth where the ray enters the proxy (0 when the camera is inside the box)
    double exit = 0.0;      // where it leaves the box; the window's plane for a window
    glm::dvec3 assetOrigin; // the ray in the asset frame (same parameter)
    glm::dvec3 assetDirection;
};

// `assetFromWorld`: the inverse of the placement's assetToWorld.
ProxyHit intersectProxy(const DrawnPlacement& placement, const glm::dmat4& assetFromWorld,
                        const PixelRay& ray);

} // namespace lf::host
