#include "CameraPath.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Scene/JsonFile.hpp"
#include "Scene/SceneAnimation.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace lf::host {
namespace {

using nlohmann::json;

// A number that stays finite as a float (paths are kept in floats).
double finiteNumber(const json& value, const std::string& field) {
    if (!value.is_number() || !std::isfinite(float(value.get<double>())))
        fail(Errc::BadAsset, field, ": expected a finite number, got ", value.dump());
    return value.get<double>();
}

double numberIn(const json& value, const std::string& field, double min, double max) {
    const double number = finiteNumber(value, field);
    if (!(number > min && number < max))
        fail(Errc::BadAsset, field, ": expected a number in (", min, ", ", max, "), got ", value.dump());
    return number;
}

glm::vec3 readVec3(const json& value, const std::string& field) {
    if (!value.is_array() || value.size() != 3)
        fail(Errc::BadAsset, field, ": expected [x, y, z], got ", value.dump());
    glm::vec3 v;
    for (int i = 0; i < 3; ++i)
        v[i] = float(finiteNumber(value[std::size_t(i)], field + "[" + std::to_string(i) + "]"));
    return v;
}

json vec3(const glm::vec3& v) {
    return {v.x, v.y, v.z};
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

PathKeys readCameraPath(const std::filesystem::path& file) {
    json root = scene::readJsonObject(file, "the camera path");
    try {
        static const char* const kFields[] = {"yfov_degrees", "znear", "zfar", "fps", "keys"};
        for (const auto& [key, value] : root.items())
            if (std::find_if(std::begin(kFields), std::end(kFields),
                             [&](const char* f) { return key == f; }) == std::end(kFields))
                fail(Errc::BadAsset, key, ": unknown field (fields: yfov_degrees, znear, zfar, fps, keys)");
        PathKeys path;
        if (root.contains("yfov_degrees"))
            path.yfov = glm::radians(float(numberIn(root["yfov_degrees"], "yfov_degrees", 0.0, 179.0)));
        if (root.contains("znear"))
            path.znear = float(numberIn(root["znear"], "znear", 0.0, 1e9));
        if (root.contains("zfar"))
            path.zfar = float(numberIn(root["zfar"], "zfar", 0.0, 1e12));
        if (!(path.zfar > path.znear))
            fail(Errc::BadAsset, "zfar: ", path.zfar, " is not beyond znear ", path.znear);
        if (root.contains("fps"))
            path.fps = float(numberIn(root["fps"], "fps", 0.0, 1000.0));
        if (!root.contains("keys") || !root["keys"].is_array() || root["keys"].empty())
            fail(Errc::BadAsset, "keys: expected a non-empty array of {time, position, target}");
        for (std::size_t i = 0; i < root["keys"].size(); ++i) {
            const json& entry = root["keys"][i];
            const std::string field = "keys[" + std::to_string(i) + "]";
            if (!entry.is_object() || !entry.contains("time"))
                fail(Errc::BadAsset, field, ".time: required number is missing");
            for (const auto& [key, value] : entry.items())
                if (key != "time" && key != "position" && key != "target")
                    fail(Errc::BadAsset, field, ".", key, ": unknown field (fields: time, position, target)");
            PathKey key;
            key.time = float(finiteNumber(entry["time"], field + ".time"));
            key.position = readVec3(entry.value("position", json()), field + ".position");
            key.target = readVec3(entry.value("target", json()), field + ".target");
            const glm::vec3 direction = key.target - key.position;
            if (!(glm::length(direction) > 0.0f))
                fail(Errc::BadAsset, field, ".target: equals the position");
            if (std::abs(glm::normalize(direction).y) > 0.9999f)
                fail(Errc::BadAsset, field,
                     ".target: straight above or below the position (the camera's up is +Y)");
            if (!path.keys.empty() && !(key.time > path.keys.back().time))
                fail(Errc::BadAsset, field, ".time: ", key.time, " is not after the previous key's ",
                     path.keys.back().time);
            path.keys.push_back(key);
        }
        return path;
    } catch (const Error& error) {
        fail(Errc::BadAsset, file.string(), ": ", error.what());
    }
}

void writeCameraPath(const std::filesystem::path& file, const PathKeys& path) {
    json keys = json::array();
    for (const PathKey& key : path.keys)
        keys.push_back({{"time", key.time}, {"position", vec3(key.position)}, {"target", vec3(key.target)}});
    json root = {{"yfov_degrees", glm::degrees(path.yfov)}, {"znear", path.znear}, {"zfar", path.zfar}};
    if (path.fps)
        root["fps"] = *path.fps;
    root["keys"] = keys;
    const std::string text = root.dump(2) + "\n";
    writeTextFileAtomically(file, text);
}

CameraPath keyedCameraPath(const PathKeys& path) {
    CameraPath camera;
    camera.duration = path.keys.back().time - path.keys.front().time;
    camera.fps = path.fps;
    camera.at = [path](float time, const std::vector<glm::mat4>&) {
        const std::vector<PathKey>& keys = path.keys;
        const float t = std::clamp(time + keys.front().time, keys.front().time, keys.back().time);
        std::size_t i = 0;
        while (i + 2 < keys.size() && keys[i + 1].time < t)
            ++i;
        const PathKey& a = keys[i];
        const PathKey& b = keys[std::min(i + 1, keys.size() - 1)];
        const float u = b.time > a.time ? (t - a.time) / (b.time - a.time) : 0.0f;
        scene::Camera result =
            scene::lookAt(glm::mix(a.position, b.position, u), glm::mix(a.target, b.target, u), path.yfov);
        result.znear = path.znear;
        result.zfar = path.zfar;
        return result;
    };
    return camera;
}

} // namespace lf::host
