#include "Scene/CaptureFiles.hpp"

#include "Core/ImageIO.hpp"
#include "Scene/Capture.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

namespace lf::scene {
namespace {

nlohmann::json matrix(const glm::mat4& m) {
    nlohmann::json out = nlohmann::json::array();
    for (int i = 0; i < 16; ++i)
        out.push_back(glm::value_ptr(m)[i]); // column-major, as glTF node matrices
    return out;
}

nlohmann::json vec3(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

} // namespace

void writeCaptureJson(const std::filesystem::path& file, const CaptureSettings& settings,
                      const CaptureReport& report) {
    nlohmann::json poses = nlohmann::json::array();
    for (const GroundTruthPose& pose : settings.groundTruth) {
        const glm::vec3 position = pose.onPlane
                                       ? gridPosition(report.grid, pose.gridPosition.x, pose.gridPosition.y)
                                       : pose.position;
        const glm::quat rotation = poseRotation(pose);
        nlohmann::json entry = {
            {"name", pose.name},
            {"on_plane", pose.onPlane},
            {"image", "ground_truth/" + pose.name + ".png"},
            {"depth", "ground_truth/" + pose.name + "_depth.pfm"},
            {"asset_position", vec3(position)},
            {"asset_rotation", {rotation.x, rotation.y, rotation.z, rotation.w}},
            {"yaw_degrees", pose.yawDegrees},
            {"pitch_degrees", pose.pitchDegrees},
            {"camera_to_world",
             matrix(cameraInAssetFrame(settings.reference, position, rotation).cameraToWorld)}};
        if (pose.onPlane)
            entry["grid_position"] = {pose.gridPosition.x, pose.gridPosition.y};
        poses.push_back(entry);
    }
    nlohmann::json root = {
        {"scene", report.scene.string()},
        {"grid", {report.grid.columns, report.grid.rows}},
        {"size", {report.grid.width, report.grid.height}},
        {"supersample", settings.supersample},
        {"fov_x_degrees", glm::degrees(report.grid.fovX)},
        {"fov_y_degrees", glm::degrees(report.spacing.verticalFov)},
        {"yfov_radians", settings.reference.yfov},
        {"znear", settings.reference.znear},
        {"zfar", settings.reference.zfar},
        {"distance", report.distance},
        {"distance_estimated", report.distanceEstimated},
        {"overlap_metres", report.overlap},
        {"spacing", {report.spacing.horizontal, report.spacing.vertical}},
        {"overlap_start", {report.spacing.overlapStartH, report.spacing.overlapStartV}},
        {"depth_range", {report.nearestDepth, report.farthestDepth}},
        {"background_visible", report.backgroundVisible},
        {"focus_range", {report.grid.focusRange->min, report.grid.focusRange->max}},
        {"d0", report.grid.d0},
        {"asset_to_world", matrix(settings.reference.cameraToWorld)},
        {"animation", settings.animation},
        {"time", settings.time},
        {"depth_maps", "depth/{row}_{col}.pfm"}, // view depth along -Z in metres, 0 where no geometry
        {"view_depth", "lightfield/depth/{row}_{col}.pfm"}, // the same maps inside the light field folder
        {"depth_spans", "depth/{row}_{col}_span.pfm"}, // nearest, farthest sample depth; covered fraction
        {"ground_truth", poses},
    };
    if (settings.depthWarp) // thesis Eq. 4.17-4.19 about the distance, from the reference camera
        root["depth_warp"] = {{"factor", *settings.depthWarp}, {"focus_distance", report.distance}};
    const std::string text = root.dump(2) + "\n";
    writeFileAtomically(file, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

} // namespace lf::scene
