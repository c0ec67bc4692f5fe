// lightfield capture: renders a glTF scene from the optimal planar camera grid of thesis §3.7 and writes
// the views, depth, metadata and ground truth ready to cook (docs/capture.md).
#include "Core/Error.hpp"
#include "Core/ProgressBar.hpp"
#include "Gpu/Context.hpp"
#include "Scene/Capture.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/SceneAnimation.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <glm/gtc/constants.hpp>

#include <cstdio>
#include <tuple>

namespace lf::tools {
namespace {

// Capture settings are double; the command line has always read them as float, and the build's content
// must not move by a rounding, so they are read as float here and widened in run().
struct CaptureArguments {
    std::string scene;
    std::string out;
    scene::CaptureSettings settings;
    std::optional<std::string> camera;
    std::optional<float> distance;
    std::optional<float> overlap;
    std::optional<float> overlapMetres;
    std::vector<NovelView> onPlane;
    std::vector<std::vector<float>> offPlane;
};

std::vector<float> parseOffPlane(const std::string& text) {
    const std::vector<float> v = cli::parseFloatList("off-plane", text, -1e6f, 1e6f);
    if (v.size() != 3 && v.size() != 5) {
        throw UsageError("--off-plane expects X,Y,Z or X,Y,Z,YAW,PITCH, got '" + text + "'");
    }
    return v;
}

Command declare(CaptureArguments& a) {
    scene::CaptureSettings& s = a.settings;
    Command command("lightfield capture", "render a glTF scene as a light field (thesis 3.7 grid)",
                    "Renders a glTF scene from a planar camera grid spaced for equal view overlap in\n"
                    "both axes (thesis §3.7, Eq. 3.9-3.18) and writes OUT/lightfield (views and\n"
                    "lightfield.json, ready for `lightfield cook`), OUT/depth, OUT/ground_truth and\n"
                    "OUT/capture.json. Without --distance the distance to the scene is estimated from a\n"
                    "render of world positions.");
    command.argument("SCENE", a.scene, "glTF 2.0 scene (.gltf or .glb)")
        .text("out", "DIR", a.out, "output folder")
        .required()
        .size("grid", "SxT", s.columns, s.rows, {kMinGridSide, kMaxGridSide}, "columns x rows of views")
        .size("size", "WxH", s.width, s.height, {1, 4096}, "view size in px")
        .integer("supersample", "N", s.supersample, {1, 8}, "render at N x the size and box-filter down")
        .section("grid placement")
        .text("camera", "NAME", a.camera, "the reference camera: a glTF node name")
        .defaultText("the first camera node")
        .number("distance", "D", a.distance, {1e-4, 1e6},
                "distance from the camera plane to the scene, metres")
        .defaultText("estimated")
        .number("overlap", "F", a.overlap, {0.0, 0.999},
                "overlap of neighbouring views at that distance, as a fraction of the short side of the view")
        .defaultText(formatNumber(s.overlapFraction))
        .number("overlap-metres", "M", a.overlapMetres, {0.0, 1e6},
                "the overlap in metres instead of a fraction")
        .integer("animation", "N", s.animation, {0, 1 << 20}, "capture the scene posed by animation N")
        .defaultText("the rest pose")
        .number("time", "T", s.time, {0.0, 1e6}, "at time T seconds of that animation")
        .section("ground truth")
        .values(
            "on-plane", "C,R", a.onPlane,
            [](const std::string& text) {
                const auto [c, r] = cli::parseFloatPair("on-plane", text);
                return NovelView{c, r};
            },
            "a ground-truth view at grid position (C, R) on the camera plane")
        .values(
            "off-plane", "X,Y,Z[,YAW,PITCH]", a.offPlane, parseOffPlane,
            "a ground-truth view at (X, Y, Z) metres in the grid's frame (+Z towards the viewer), turned by "
            "YAW and PITCH degrees");
    return command;
}

scene::CaptureSettings captureSettings(const CaptureArguments& a) {
    scene::CaptureSettings settings = a.settings;
    if (a.distance) {
        settings.distance = *a.distance;
    }
    if (a.overlap) {
        settings.overlapFraction = *a.overlap;
    }
    if (a.overlapMetres) {
        settings.overlapMetres = *a.overlapMetres;
    }
    for (std::size_t i = 0; i < a.onPlane.size(); ++i) {
        settings.groundTruth.push_back(
            {"on_plane_" + std::to_string(i), true, {a.onPlane[i].column, a.onPlane[i].row}});
    }
    for (std::size_t i = 0; i < a.offPlane.size(); ++i) {
        const std::vector<float>& v = a.offPlane[i];
        scene::GroundTruthPose pose;
        pose.name = "off_plane_" + std::to_string(i);
        pose.onPlane = false;
        pose.position = {v[0], v[1], v[2]};
        if (v.size() == 5) {
            pose.yawDegrees = v[3];
            pose.pitchDegrees = v[4];
        }
        settings.groundTruth.push_back(pose);
    }
    return settings;
}

int run(const CaptureArguments& a) {
    scene::CaptureSettings settings = captureSettings(a);
    const scene::Scene scene = scene::loadGltf(a.scene);
    if (settings.animation >= int(scene.animations.size()))
        throw UsageError("--animation " + std::to_string(settings.animation) + ": the scene has " +
                         std::to_string(scene.animations.size()) + " animations");
    const int cameraNode = scene::findCameraNode(scene, a.camera);
    settings.reference = scene::cameraOfNode(
        scene, cameraNode, scene::worldTransformsAt(scene, settings.animation, settings.time));

    gpu::Context context;
    ProgressBar bar("capturing");
    const scene::CaptureReport report =
        scene::captureLightField(context, scene, settings, a.out, bar.callback());
    std::printf("captured %s: %d x %d views of %d x %d px on %s\n", a.out.c_str(), report.grid.columns,
                report.grid.rows, report.grid.width, report.grid.height, context.deviceName().c_str());
    std::printf("  distance %.4g m (%s), overlap %.4g m, spacing %.4g x %.4g m, fov %.4g x %.4g deg\n",
                report.distance, report.distanceEstimated ? "estimated" : "given", report.overlap,
                report.spacing.horizontal, report.spacing.vertical,
                report.grid.fovX * 180.0 / glm::pi<double>(),
                report.spacing.verticalFov * 180.0 / glm::pi<double>());
    std::printf("  depth %.4g..%.4g m%s, focus range %.4g..%.4g px, %zu ground-truth views\n",
                report.nearestDepth, report.farthestDepth, report.backgroundVisible ? " + background" : "",
                double(report.grid.focusRange->min), double(report.grid.focusRange->max),
                settings.groundTruth.size());
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> captureCommand() {
    return std::make_unique<cli::DeclaredCommand<CaptureArguments>>(declare, run);
}

} // namespace lf::tools
