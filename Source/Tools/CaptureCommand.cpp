// lightfield capture: renders a glTF scene from the optimal planar camera grid of thesis §3.7 and writes
// the views, depth, metadata and ground truth ready to cook (docs/capture.md).
#include "Core/Error.hpp"
#include "Gpu/Context.hpp"
#include "Scene/Capture.hpp"
#include "Scene/GltfLoader.hpp"
#include "Scene/SceneAnimation.hpp"
#include "Tools/ArgumentParser.hpp"
#include "Tools/Commands.hpp"
#include "Tools/ProgressBar.hpp"
#include "Tools/ValueParsing.hpp"

#include <glm/gtc/constants.hpp>

#include <cstdio>
#include <sstream>
#include <tuple>

namespace lf::tools {
namespace {

ArgumentParser captureParser() {
    ArgumentParser parser(
        "lightfield capture", "SCENE.gltf|.glb --out DIR [options]",
        "Renders a glTF scene from a planar camera grid spaced for equal view overlap in\n"
        "both axes (thesis §3.7, Eq. 3.9-3.18) and writes OUT/lightfield (views and\n"
        "lightfield.json, ready for `lightfield cook`), OUT/depth, OUT/ground_truth and\n"
        "OUT/capture.json. Without --distance the distance to the scene is estimated from a\n"
        "render of world positions.");
    parser.positional("SCENE", "glTF 2.0 scene (.gltf or .glb)")
        .option("out", "DIR", "output folder")
        .option("grid", "SxT", "columns x rows of views, 2..64 each (default 7x7)")
        .option("size", "WxH", "view size in px (default 256x256)")
        .option("supersample", "N", "render at N x the size and box-filter down, 1..8 (default 2)")
        .section("grid placement")
        .option("camera", "NAME", "the reference camera: a glTF node name (default: the first camera node)")
        .option("distance", "D", "distance from the camera plane to the scene, metres (default: estimated)")
        .option("overlap", "F",
                "overlap of neighbouring views at that distance, as a fraction of the short "
                "side of the view, 0..1 (default 0.9)")
        .option("overlap-metres", "M", "the overlap in metres instead of a fraction")
        .option("animation", "N", "capture the scene posed by animation N (default: the rest pose)")
        .option("time", "T", "at time T seconds of that animation (default 0)")
        .section("ground truth")
        .option("on-plane", "C,R", "a ground-truth view at grid position (C, R) on the camera plane", true)
        .option("off-plane", "X,Y,Z[,YAW,PITCH]",
                "a ground-truth view at (X, Y, Z) metres in the grid's frame (+Z towards the viewer), "
                "turned by YAW and PITCH degrees",
                true);
    return parser;
}

std::vector<float> parseNumbers(const std::string& option, const std::string& text) {
    std::vector<float> values;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        values.push_back(parseFloat(option, item, -1e6f, 1e6f));
    return values;
}

} // namespace

int runCapture(std::span<const std::string> arguments) {
    const ArgumentParser parser = captureParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    const auto out = parsed.value("out");
    if (!out)
        throw UsageError("'lightfield capture' needs --out DIR");
    scene::CaptureSettings settings;
    if (const auto text = parsed.value("grid"))
        std::tie(settings.columns, settings.rows) = parseSize("grid", *text, 64);
    if (const auto text = parsed.value("size"))
        std::tie(settings.width, settings.height) = parseSize("size", *text, 4096);
    if (const auto text = parsed.value("supersample"))
        settings.supersample = parseInt("supersample", *text, 1, 8);
    if (const auto text = parsed.value("distance"))
        settings.distance = parseFloat("distance", *text, 1e-4f, 1e6f);
    if (const auto text = parsed.value("overlap"))
        settings.overlapFraction = parseFloat("overlap", *text, 0.0f, 0.999f);
    if (const auto text = parsed.value("overlap-metres"))
        settings.overlapMetres = parseFloat("overlap-metres", *text, 0.0f, 1e6f);
    if (const auto text = parsed.value("animation"))
        settings.animation = parseInt("animation", *text, 0, 1 << 20);
    if (const auto text = parsed.value("time"))
        settings.time = parseFloat("time", *text, 0.0f, 1e6f);
    int index = 0;
    for (const std::string& text : parsed.values("on-plane")) {
        const auto [c, r] = parseFloatPair("on-plane", text);
        settings.groundTruth.push_back({"on_plane_" + std::to_string(index++), true, {c, r}});
    }
    index = 0;
    for (const std::string& text : parsed.values("off-plane")) {
        const std::vector<float> v = parseNumbers("off-plane", text);
        if (v.size() != 3 && v.size() != 5)
            throw UsageError("--off-plane expects X,Y,Z or X,Y,Z,YAW,PITCH, got '" + text + "'");
        scene::GroundTruthPose pose;
        pose.name = "off_plane_" + std::to_string(index++);
        pose.onPlane = false;
        pose.position = {v[0], v[1], v[2]};
        if (v.size() == 5) {
            pose.yawDegrees = v[3];
            pose.pitchDegrees = v[4];
        }
        settings.groundTruth.push_back(pose);
    }

    const scene::Scene scene = scene::loadGltf(parsed.positionals[0]);
    if (settings.animation >= int(scene.animations.size()))
        throw UsageError("--animation " + std::to_string(settings.animation) + ": the scene has " +
                         std::to_string(scene.animations.size()) + " animations");
    const int cameraNode = scene::findCameraNode(scene, parsed.value("camera"));
    settings.reference = scene::cameraOfNode(
        scene, cameraNode, scene::worldTransformsAt(scene, settings.animation, settings.time));

    gpu::Context context;
    ProgressBar bar("capturing");
    const scene::CaptureReport report =
        scene::captureLightField(context, scene, settings, *out, bar.callback());
    std::printf("captured %s: %d x %d views of %d x %d px on %s\n", out->c_str(), report.grid.columns,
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

} // namespace lf::tools
