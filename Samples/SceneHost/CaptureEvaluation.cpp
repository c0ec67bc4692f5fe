#include "CaptureEvaluation.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Transfer.hpp"
#include "LightFieldPass.hpp"
#include "Scene/SceneRasteriser.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>

namespace lf::host {
namespace {

glm::mat4 readMatrix(const nlohmann::json& value, const std::string& field) {
    if (!value.is_array() || value.size() != 16)
        fail(Errc::BadAsset, field, ": expected 16 numbers (column-major matrix)");
    glm::mat4 m;
    for (int i = 0; i < 16; ++i)
        glm::value_ptr(m)[i] = value[std::size_t(i)].get<float>();
    return m;
}

struct Pose {
    std::string name;
    bool onPlane = false;
    glm::mat4 cameraToWorld{1.0f};
    std::filesystem::path image;
};

struct CaptureFile {
    int width = 0, height = 0;
    float yfov = 0.0f, znear = 0.1f, zfar = 100.0f;
    glm::mat4 assetToWorld{1.0f};
    glm::vec2 extent{0.0f};
    float distanceDisparity = 0.0f; // disparity of the capture distance: the blend's focus
    std::vector<Pose> poses;
};

CaptureFile readCapture(const std::filesystem::path& folder) {
    const auto file = folder / "capture.json";
    std::ifstream stream(file);
    if (!stream)
        fail(Errc::BadAsset, file.string(), ": cannot open (run `lightfield capture` first)");
    try {
        const nlohmann::json root = nlohmann::json::parse(stream);
        CaptureFile capture;
        capture.width = root.at("size").at(0).get<int>();
        capture.height = root.at("size").at(1).get<int>();
        capture.yfov = root.at("yfov_radians").get<float>();
        capture.znear = root.at("znear").get<float>();
        capture.zfar = root.at("zfar").get<float>();
        capture.assetToWorld = readMatrix(root.at("asset_to_world"), "asset_to_world");
        const int columns = root.at("grid").at(0).get<int>(), rows = root.at("grid").at(1).get<int>();
        const double sx = root.at("spacing").at(0).get<double>(), sy = root.at("spacing").at(1).get<double>();
        capture.extent = glm::vec2(float(sx * (columns - 1)), float(sy * (rows - 1)));
        const double fx =
            capture.width / (2.0 * std::tan(glm::radians(root.at("fov_x_degrees").get<double>()) / 2.0));
        capture.distanceDisparity = float(sx * fx / root.at("distance").get<double>());
        for (const nlohmann::json& entry : root.at("ground_truth")) {
            Pose pose;
            pose.name = entry.at("name").get<std::string>();
            pose.onPlane = entry.at("on_plane").get<bool>();
            pose.cameraToWorld = readMatrix(entry.at("camera_to_world"), "ground_truth." + pose.name);
            pose.image = folder / entry.at("image").get<std::string>();
            capture.poses.push_back(pose);
        }
        if (capture.poses.empty())
            fail(Errc::BadAsset, "ground_truth: no poses (capture with --on-plane / --off-plane)");
        return capture;
    } catch (const nlohmann::json::exception& error) {
        fail(Errc::BadAsset, file.string(), ": ", error.what());
    } catch (const Error& error) {
        fail(error.category(), file.string(), ": ", error.what());
    }
}

scene::FocusMode focusMode(const std::string& name) {
    if (name == "live")
        return scene::FocusMode::Live;
    if (name == "precomputed")
        return scene::FocusMode::Precomputed;
    if (name == "hybrid")
        return scene::FocusMode::Hybrid;
    fail(Errc::InvalidArgument, "focus mode '", name, "' is not live, precomputed or hybrid");
}

// A scene with nothing but the window, placed where the grid was.
scene::Scene windowScene(const CaptureFile& capture, const std::filesystem::path& asset,
                         scene::FocusMode focus) {
    scene::Scene scene;
    scene.source = "capture.json";
    scene::Node node;
    node.name = "captured_window";
    node.matrix = capture.assetToWorld;
    node.lightField = 0;
    scene.nodes.push_back(node);
    scene.rootNodes.push_back(0);
    scene::LightFieldPlacement placement;
    placement.node = 0;
    placement.asset = asset;
    placement.proxy = scene::ProxyKind::Window;
    placement.size = capture.extent;
    placement.focus = focus;
    scene.lightFields.push_back(placement);
    return scene;
}

} // namespace

EvaluationResult evaluateCapture(const EvaluationSettings& settings) {
    const CaptureFile capture = readCapture(settings.captureFolder);
    const std::filesystem::path asset = settings.asset.value_or(settings.captureFolder / "lightfield");
    const scene::Scene scene = windowScene(capture, asset, focusMode(settings.focus));

    gpu::Context context;
    scene::SceneRasteriser rasteriser(context, scene);
    auto target = rasteriser.createTarget(std::uint32_t(capture.width), std::uint32_t(capture.height));
    EvaluationResult result;
    result.device = context.deviceName();
    result.blendFocus = capture.distanceDisparity;
    auto perPixel = createLightFieldPass(context, scene);
    auto blend = createLightFieldPass(context, scene, PassOptions{capture.distanceDisparity});
    result.passDescription = perPixel->description();
    const std::vector<glm::mat4> world{capture.assetToWorld};
    std::uint64_t frame = 0;
    auto render = [&](LightFieldPass& pass, const scene::Camera& camera) {
        const FrameInfo info{++frame, frame - 1};
        context.submitAndWait([&](VkCommandBuffer cmd) {
            rasteriser.record(cmd, *target, camera, world, scene::Lighting{});
            pass.record(cmd, *target, camera, world, info);
        });
        return gpu::readbackRGBA8(context, target->colour());
    };
    if (settings.saveFolder)
        std::filesystem::create_directories(*settings.saveFolder);
    for (const Pose& pose : capture.poses) {
        scene::Camera camera;
        camera.cameraToWorld = pose.cameraToWorld;
        camera.yfov = capture.yfov;
        camera.znear = capture.znear;
        camera.zfar = capture.zfar;
        const ImageF truth = toFloat(loadImage(pose.image));
        PoseResult row;
        row.name = pose.name;
        row.onPlane = pose.onPlane;
        const auto start = std::chrono::steady_clock::now();
        const ImageRGBA8 rendered = render(*perPixel, camera);
        row.milliseconds =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        const ImageRGBA8 blended = render(*blend, camera);
        row.psnr = psnr(toFloat(rendered), truth);
        row.psnrBlend = psnr(toFloat(blended), truth);
        if (settings.saveFolder) {
            writePng(*settings.saveFolder / (pose.name + ".png"), rendered);
            writePng(*settings.saveFolder / (pose.name + "_blend.png"), blended);
        }
        result.poses.push_back(row);
    }
    return result;
}

} // namespace lf::host
