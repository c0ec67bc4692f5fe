#include "CameraPath.hpp"

#include "Core/Error.hpp"
#include "Scene/SceneAnimation.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace lf::host {
namespace {

struct Key {
    float time = 0.0f;
    glm::vec3 position{0.0f};
    glm::vec3 target{0.0f, 0.0f, -1.0f};
};

glm::vec3 readVec3(const nlohmann::json& value, const std::string& field) {
    if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
        !value[2].is_number())
        fail(Errc::BadAsset, field, ": expected [x, y, z], got ", value.dump());
    return {value[0].get<float>(), value[1].get<float>(), value[2].get<float>()};
}

} // namespace

CameraPath gltfCameraPath(const scene::Scene& scene, int node, int animation) {
    CameraPath path;
    if (animation >= 0 && std::size_t(animation) < scene.animations.size())
        path.duration = scene.animations[std::size_t(animation)].duration();
    const scene::Scene* source = &scene;
    path.at = [source, node](float, const std::vector<glm::mat4>& world) {
        return scene::cameraOfNode(*source, node, world);
    };
    return path;
}

CameraPath jsonCameraPath(const std::filesystem::path& file) {
    std::ifstream stream(file);
    if (!stream)
        fail(Errc::BadAsset, file.string(), ": cannot open the camera path");
    try {
        nlohmann::json root;
        try {
            root = nlohmann::json::parse(stream);
        } catch (const nlohmann::json::exception& error) {
            fail(Errc::BadAsset, "not valid JSON: ", error.what());
        }
        if (!root.is_object())
            fail(Errc::BadAsset, "the top level is not an object");
        float yfov = 0.9f;
        if (root.contains("yfov_degrees")) {
            if (!root["yfov_degrees"].is_number() || root["yfov_degrees"].get<float>() <= 0.0f ||
                root["yfov_degrees"].get<float>() >= 179.0f)
                fail(Errc::BadAsset, "yfov_degrees: expected a number in (0, 179), got ",
                     root["yfov_degrees"].dump());
            yfov = glm::radians(root["yfov_degrees"].get<float>());
        }
        for (const auto& [key, value] : root.items())
            if (key != "yfov_degrees" && key != "keys")
                fail(Errc::BadAsset, key, ": unknown field (fields: yfov_degrees, keys)");
        if (!root.contains("keys") || !root["keys"].is_array() || root["keys"].empty())
            fail(Errc::BadAsset, "keys: expected a non-empty array of {time, position, target}");
        std::vector<Key> keys;
        for (std::size_t i = 0; i < root["keys"].size(); ++i) {
            const nlohmann::json& entry = root["keys"][i];
            const std::string field = "keys[" + std::to_string(i) + "]";
            if (!entry.is_object() || !entry.contains("time") || !entry["time"].is_number())
                fail(Errc::BadAsset, field, ".time: required number is missing");
            Key key;
            key.time = entry["time"].get<float>();
            key.position = readVec3(entry.value("position", nlohmann::json()), field + ".position");
            key.target = readVec3(entry.value("target", nlohmann::json()), field + ".target");
            if (glm::length(key.target - key.position) <= 0.0f)
                fail(Errc::BadAsset, field, ".target: equals the position");
            if (!keys.empty() && key.time <= keys.back().time)
                fail(Errc::BadAsset, field, ".time: ", key.time, " is not after the previous key's ",
                     keys.back().time);
            keys.push_back(key);
        }
        CameraPath path;
        path.duration = keys.back().time - keys.front().time;
        path.at = [keys, yfov](float time, const std::vector<glm::mat4>&) {
            const float t = std::clamp(time + keys.front().time, keys.front().time, keys.back().time);
            std::size_t i = 0;
            while (i + 2 < keys.size() && keys[i + 1].time < t)
                ++i;
            const Key& a = keys[i];
            const Key& b = keys[std::min(i + 1, keys.size() - 1)];
            const float u = b.time > a.time ? (t - a.time) / (b.time - a.time) : 0.0f;
            return scene::lookAt(glm::mix(a.position, b.position, u), glm::mix(a.target, b.target, u), yfov);
        };
        return path;
    } catch (const Error& error) {
        fail(error.category(), file.string(), ": ", error.what());
    }
}

} // namespace lf::host
