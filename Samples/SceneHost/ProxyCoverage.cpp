#include "ProxyCoverage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf::host {

PixelRay pixelRay(const scene::Camera& camera, double aspect, double x, double y, int width, int height) {
    const double tanHalf = std::tan(double(camera.yfov) / 2.0);
    const double ndcX = (x + 0.5) / width * 2.0 - 1.0;
    const double ndcY = (y + 0.5) / height * 2.0 - 1.0; // image rows go down
    const glm::dvec3 local(ndcX * tanHalf * aspect, -ndcY * tanHalf, -1.0);
    const glm::dmat4 toWorld(camera.cameraToWorld);
    return {glm::dvec3(toWorld[3]), glm::dmat3(toWorld) * local};
}

ProxyHit intersectProxy(const DrawnPlacement& placement, const glm::dmat4& assetFromWorld,
                        const PixelRay& ray) {
    ProxyHit result;
    const glm::dvec3 o = glm::dvec3(assetFromWorld * glm::dvec4(ray.origin, 1.0));
    const glm::dvec3 d = glm::dmat3(assetFromWorld) * ray.direction;
    result.assetOrigin = o;
    result.assetDirection = d;
    const glm::dvec3 lo(placement.proxyMin), hi(placement.proxyMax);
    if (!placement.box) {
        // The window is seen from its front (the viewer's side, z > 0) only.
        if (!(o.z > 0.0 && d.z < 0.0))
            return result;
        const double t = -o.z / d.z;
        const glm::dvec3 p = o + t * d;
        if (p.x < lo.x || p.x > hi.x || p.y < lo.y || p.y > hi.y)
            return result;
        result = {true, t, t, o, d};
        return result;
    }
    double enter = -std::numeric_limits<double>::infinity();
    double exit = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-12) {
            if (o[k] < lo[k] || o[k] > hi[k])
                return result;
            continue;
        }
        const double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
        enter = std::max(enter, std::min(t0, t1));
        exit = std::min(exit, std::max(t0, t1));
    }
    if (!(exit > 0.0 && exit >= enter))
        return result;
    result = {true, std::max(enter, 0.0), exit, o, d};
    return result;
}

} // namespace lf::host
