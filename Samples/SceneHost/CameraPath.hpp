#pragma once
// Where the host camera is at each time: a glTF camera node moved by the scene's animation, or a JSON camera
// path (docs/scene-host.md): keys of position and look-at target, interpolated linearly.
#include "Scene/Camera.hpp"
#include "Scene/SceneModel.hpp"

#include <filesystem>
#include <functional>
#include <vector>

namespace lf::host {

struct CameraPath {
    float duration = 0.0f; // seconds; 0 for a still camera
    std::function<scene::Camera(float time, const std::vector<glm::mat4>& world)> at;
};

// The camera of `node`, posed by whatever animation the host plays (the world matrices passed to at()).
CameraPath gltfCameraPath(const scene::Scene& scene, int node, int animation);

// A JSON camera path; errors name the file and the field ("path.json: keys[2].target: ...").
CameraPath jsonCameraPath(const std::filesystem::path& file);

} // namespace lf::host
