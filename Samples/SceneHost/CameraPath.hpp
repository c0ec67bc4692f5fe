#pragma once
// Where the host camera is at each time: a glTF camera node moved by the scene's animation, or a camera path
// of keys (a JSON file, docs/scene-host.md, or one generated along a placement, GeneratedPaths.hpp):
// positions and look-at targets interpolated linearly, with the frame rate of the camera's motion when the
// path has one.
#include "Scene/Camera.hpp"
#include "Scene/SceneModel.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

namespace lf::host {

struct CameraPath {
    float duration = 0.0f;    // seconds; 0 for a still camera
    std::optional<float> fps; // frames per second of camera motion, when the path says
    std::function<scene::Camera(float time, const std::vector<glm::mat4>& world)> at;
};

// The camera of `node`, posed by whatever animation the host plays (the world matrices passed to at()).
CameraPath gltfCameraPath(const scene::Scene& scene, int node, int animation);

struct PathKey {
    float time = 0.0f; // seconds, strictly increasing
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f, 0.0f, -1.0f};
};

// A camera path as keys, as the JSON file holds it.
struct PathKeys {
    float yfov = 0.9f; // radians
    float znear = 0.05f;
    float zfar = 500.0f;
    std::optional<float> fps;
    std::vector<PathKey> keys;
};

// Reads a JSON camera path; errors name the file and the field ("path.json: keys[2].target: ...").
PathKeys readCameraPath(const std::filesystem::path& file);
// Writes `keys` in the format readCameraPath reads (atomically).
void writeCameraPath(const std::filesystem::path& file, const PathKeys& keys);
// The camera along the keys; `keys` must be valid (as readCameraPath returns them).
CameraPath keyedCameraPath(const PathKeys& keys);

inline CameraPath jsonCameraPath(const std::filesystem::path& file) {
    return keyedCameraPath(readCameraPath(file));
}

} // namespace lf::host
