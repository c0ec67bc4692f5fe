#include "GeneratedPaths.hpp"

#include "Core/Error.hpp"

#include <cmath>
#include <functional>

namespace lf::host {
namespace {

// An asset-frame camera position (in grid widths) and look-at target for u in [0, 1].
using PathShape = std::function<std::pair<glm::vec3, glm::vec3>(float u)>;

// The camera on a sphere of `radius` around `centre`, turned by yaw about +Y and pitch about +X (degrees).
glm::vec3 onSphere(const glm::vec3& centre, float radius, float yawDegrees, float pitchDegrees) {
    const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
    return centre + radius * glm::vec3(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                                       std::cos(yaw) * std::cos(pitch));
}

// Piecewise-linear (yaw, pitch) through `corners` at constant angular speed.
glm::vec2 alongCorners(const std::vector<glm::vec2>& corners, float u) {
    float total = 0.0f;
    for (std::size_t i = 1; i < corners.size(); ++i)
        total += glm::length(corners[i] - corners[i - 1]);
    float along = u * total;
    for (std::size_t i = 1; i < corners.size(); ++i) {
        const float length = glm::length(corners[i] - corners[i - 1]);
        if (along <= length || i + 1 == corners.size())
            return glm::mix(corners[i - 1], corners[i],
                            length > 0.0f ? std::min(along / length, 1.0f) : 0.0f);
        along -= length;
    }
    return corners.back();
}

PathShape shapeOf(const std::string& name, float distance) {
    const glm::vec3 centre(0.0f);
    if (name == "dolly")
        return [=](float u) {
            return std::pair{glm::vec3(0.0f, 0.0f, 0.2f * std::pow(10.0f / 0.2f, u)), centre};
        };
    if (name == "sweep") {
        const float radius = distance > 0.0f ? distance : 1.5f;
        return [=](float u) {
            static const std::vector<glm::vec2> corners{{0, 0},   {-30, 0}, {30, 0}, {0, 0},
                                                        {0, -15}, {0, 15},  {0, 0}};
            const glm::vec2 angles = alongCorners(corners, u);
            return std::pair{onSphere(centre, radius, angles.x, angles.y), centre};
        };
    }
    if (name == "orbit") {
        const float radius = distance > 0.0f ? distance : 3.0f;
        return [=](float u) {
            return std::pair{onSphere(centre, radius, -60.0f + 120.0f * u, 0.0f), centre};
        };
    }
    if (name == "away") // three legs of equal length; the proxy out of sight in each
        return [=](float u) {
            const float leg = std::min(std::floor(u * 3.0f), 2.0f), t = u * 3.0f - leg;
            if (leg == 0.0f) { // 2 w in front, looking away from the window (it is behind the camera)
                const glm::vec3 p(-1.0f + 2.0f * t, 0.0f, 2.0f);
                return std::pair{p, p + glm::vec3(0, 0, 1)};
            }
            if (leg == 1.0f) { // 2 w in front, looking along +X (the window 90 degrees off the view axis)
                const glm::vec3 p(0.0f, 0.0f, 2.0f + t);
                return std::pair{p, p + glm::vec3(1, 0, 0)};
            }
            // 2 w behind the window's plane, looking at its back
            const glm::vec3 p(-0.5f + t, 0.0f, -2.0f);
            return std::pair{p, glm::vec3(p.x, 0.0f, 0.0f)};
        };
    fail(Errc::InvalidArgument, "camera path '", name, "' is not a generated path (", kGeneratedPathNames,
         ") or a .json file");
}

} // namespace

bool isGeneratedPath(const std::string& name) {
    return name == "dolly" || name == "sweep" || name == "orbit" || name == "away";
}

PathKeys generatePath(const std::string& name, const PathAnchor& anchor,
                      const GeneratedPathSettings& settings) {
    if (!(settings.duration >= 0.0f && settings.duration <= 3600.0f))
        fail(Errc::InvalidArgument, "path duration ", settings.duration, " s is not in 0..3600");
    if (!(settings.fps > 0.0f && settings.fps <= 1000.0f))
        fail(Errc::InvalidArgument, "path frame rate ", settings.fps, " is not in (0, 1000]");
    if (!(settings.yfovDegrees > 0.0f && settings.yfovDegrees < 179.0f))
        fail(Errc::InvalidArgument, "path field of view ", settings.yfovDegrees,
             " degrees is not in (0, 179)");
    if (!(settings.distance >= 0.0f && settings.distance <= 1000.0f))
        fail(Errc::InvalidArgument, "path distance ", settings.distance, " grid widths is not in 0..1000");
    if (!(anchor.gridWidth > 0.0f))
        fail(Errc::InvalidArgument, "the placement's grid has no width");
    const PathShape shape = shapeOf(name, settings.distance);
    const float worldPerWidth = anchor.gridWidth * glm::length(glm::vec3(anchor.assetToWorld[0]));
    PathKeys path;
    path.yfov = glm::radians(settings.yfovDegrees);
    path.znear = 0.02f * worldPerWidth; // a tenth of the dolly's nearest distance
    path.zfar = 5000.0f * worldPerWidth;
    path.fps = settings.fps;
    const int frames = std::max(1, int(std::lround(settings.duration * settings.fps)) + 1);
    for (int i = 0; i < frames; ++i) {
        const float u = frames > 1 ? float(i) / float(frames - 1) : 0.0f;
        const auto [position, target] = shape(u);
        const auto toWorld = [&](const glm::vec3& p) {
            return glm::vec3(anchor.assetToWorld * glm::vec4(p * anchor.gridWidth, 1.0f));
        };
        path.keys.push_back({float(i) / settings.fps, toWorld(position), toWorld(target)});
    }
    if (path.keys.size() == 1) // a still camera: a second key a frame later, so the path has a duration
        path.keys.push_back({1.0f / settings.fps, path.keys[0].position, path.keys[0].target});
    return path;
}

} // namespace lf::host
