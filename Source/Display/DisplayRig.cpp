#include "Display/DisplayRig.hpp"

#include "Core/Error.hpp"
#include "Display/QuiltLayout.hpp"

#include <cmath>
#include <numbers>

namespace lf::display {

std::vector<RigCamera> displayRig(const glm::mat4& cameraToWorld, float focusDistance, double viewConeDegrees,
                                  int count) {
    if (count < 1 || count > kMaxQuiltViews)
        fail(Errc::InvalidArgument, "a display rig has 1..", kMaxQuiltViews, " cameras, got ", count);
    if (!(viewConeDegrees > 0.0 && viewConeDegrees < 180.0))
        fail(Errc::InvalidArgument, "view cone ", viewConeDegrees, " degrees is not in (0, 180)");
    if (!(focusDistance > 0.0f) || !std::isfinite(focusDistance))
        fail(Errc::InvalidArgument, "the zero-parallax plane's distance must be positive, got ",
             focusDistance);
    const double halfCone = viewConeDegrees * std::numbers::pi / 360.0;
    const glm::vec3 right = glm::vec3(cameraToWorld[0]);
    std::vector<RigCamera> rig;
    rig.reserve(std::size_t(count));
    for (int i = 0; i < count; ++i) {
        const double angle = count == 1 ? 0.0 : (double(i) / double(count - 1) - 0.5) * 2.0 * halfCone;
        RigCamera camera;
        camera.offset = float(double(focusDistance) * std::tan(angle));
        camera.cameraToWorld = cameraToWorld;
        camera.cameraToWorld[3] += glm::vec4(camera.offset * right, 0.0f);
        rig.push_back(camera);
    }
    return rig;
}

glm::mat4 shearedProjection(const glm::mat4& projection, float offset, float focusDistance) {
    glm::mat4 result = projection;
    result[2][0] -= projection[0][0] * offset / focusDistance;
    return result;
}

} // namespace lf::display
