// lightfield-scene: the glTF sample scene host (docs/scene-host.md). Renders a glTF scene headless with the
// project's rasteriser, draws the light fields it places through the render-graph node, and writes PNG
// stills and an MP4, printing per-stage frame timings.
#include "CommandLine/Command.hpp"
#include "Core/Error.hpp"
#include "Display/DisplayPresets.hpp"
#include "SceneHost.hpp"
#include "ToolError.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace {

using lf::cli::Command;
using lf::cli::UsageError;

struct HostArguments {
    lf::host::HostSettings settings;
    std::string scene;
    std::string out;
    bool noLightFields = false;
};

Command hostCommand(HostArguments& a) {
    using namespace std::string_view_literals;
    static constexpr std::array kVideoCodecs{std::pair{0, "auto"sv}, std::pair{1, "h264"sv},
                                             std::pair{2, "mpeg4"sv}};
    lf::host::HostSettings& s = a.settings;
    Command command("lightfield-scene", "the glTF sample scene host",
                    "Renders a glTF 2.0 scene headless (lavapipe or a GPU) with its LF_light_field\n"
                    "placements, writes PNG stills and an MP4, and prints per-stage frame timings.");
    command.argument("SCENE", a.scene, "glTF 2.0 scene (.gltf or .glb)")
        .text("out", "DIR", a.out, "output folder")
        .required()
        .size("size", "WxH", s.width, s.height, {1, 8192}, "frame size in px, even (4:2:0 video)")
        .integer("frames", "N", s.frames, {1, 100000}, "frames over the camera's animation or path")
        .integer("fps", "N", s.fps, {1, 240}, "video frame rate")
        .section("camera")
        .text("camera", "NAME", s.cameraNode, "camera node")
        .defaultText("the first camera node")
        .integer("animation", "N", s.animation, {0, 1 << 20}, "animation to play")
        .defaultText("the first that moves the camera")
        .text("camera-path", "FILE", s.cameraPath,
              "a JSON camera path instead of a glTF camera (docs/scene-host.md)")
        .section("output")
        .integerList("stills", "LIST", s.stills, {0, 100000}, "frame indices written as frame_NNNN.png")
        .flag("all-frames", s.allFrames, "write every frame as PNG")
        .text("video", "FILE", s.video, "the MP4")
        .defaultText("OUT/<scene>.mp4")
        .flag("no-video", s.noVideo, "write no MP4")
        .value(
            "video-codec", "auto|h264|mpeg4", s.videoCodec,
            [](const std::string& text) {
                lf::cli::parseName("video-codec", text, lf::cli::NameTable<int>(kVideoCodecs));
                return text;
            },
            "H.264 (libx264) when present, else MPEG-4")
        .text("timings-json", "FILE", s.timingsJson, "per-stage timings of every frame as JSON")
        .flag("no-light-fields", a.noLightFields, "draw only the opaque scene")
        .section("3D displays (docs/scene-host.md \"Quilts\")")
        .text("quilt", "PRESET|CxR", s.quilt,
              "each frame a quilt of a multi-view display's cameras: a device preset (" +
                  lf::display::presetNames() + ") or CxR tiles of --size")
        .number("quilt-focus", "M", s.quiltFocus, {0.001, 1e5},
                "the zero-parallax plane's distance from the camera, metres")
        .defaultText("the nearest light field's")
        .number("quilt-cone", "DEG", s.quiltCone, {1.0, 179.0}, "the view cone")
        .defaultText("the preset's, else 40")
        .flag("quilt-check", s.quiltCheck,
              "also draw every camera alone and compare its tile with it (PSNR, GPU time per view)")
        .text("lenticular", "CALIBRATION", s.lenticular,
              "with --quilt: also write each still interleaved for this device calibration")
        .check([&a] {
            if (a.settings.width % 2 || a.settings.height % 2) {
                throw UsageError("--size must be even in both sides (4:2:0 video), got '" +
                                 std::to_string(a.settings.width) + "x" + std::to_string(a.settings.height) +
                                 "'");
            }
            if ((a.settings.quiltFocus || a.settings.quiltCone || a.settings.quiltCheck ||
                 a.settings.lenticular) &&
                !a.settings.quilt)
                throw UsageError("--quilt-focus, --quilt-cone, --quilt-check and --lenticular need --quilt");
            a.settings.scene = a.scene;
            a.settings.out = a.out;
            a.settings.lightFields = !a.noLightFields;
        });
    return command;
}

} // namespace

int main(int argc, char** argv) {
    try {
        HostArguments arguments;
        if (!hostCommand(arguments).parse(std::vector<std::string>(argv + 1, argv + argc)))
            return 0;
        const lf::host::HostSettings& settings = arguments.settings;
        const lf::host::HostResult result = lf::host::runHost(settings);
        std::printf("rendered %d frames of %dx%d on %s; light fields: %s\n", result.frames, settings.width,
                    settings.height, result.deviceName.c_str(), result.lightFields.c_str());
        if (!result.video.empty())
            std::printf("video: %s (%s, %d fps)\n", result.video.string().c_str(), result.videoCodec.c_str(),
                        settings.fps);
        for (const auto& still : result.stills)
            std::printf("still: %s\n", still.string().c_str());
        for (const auto& panel : result.panels)
            std::printf("interleaved: %s\n", panel.string().c_str());
        if (result.quilt) {
            const lf::host::QuiltSummary& quilt = *result.quilt;
            std::printf("quilt %s, zero-parallax plane %.3f m\n", quilt.layout.c_str(), quilt.focusDistance);
            std::printf("light fields, GPU per view: %.3f ms in one %d-camera execute",
                        quilt.lightFieldMsPerView, quilt.views);
            if (settings.quiltCheck)
                std::printf(", %.3f ms drawn alone (a single-view frame of the tile's size); worst tile %d "
                            "against its camera alone: PSNR %.2f dB",
                            quilt.aloneMsPerView, quilt.worstTile, quilt.minPsnr);
            std::printf("\n");
            // Issue 14 item 4: the node's device memory per view (its focus maps are per camera; the assets'
            // views are shared by every camera, so their share per view falls with N).
            const auto kib = [](std::uint64_t bytes) {
                return double(bytes) / 1024.0;
            };
            const double views = std::max(quilt.views, 1);
            std::printf("light fields, memory: focus maps %.1f KiB per view (%.1f KiB for %d cameras)",
                        kib(quilt.focusMapBytes) / views, kib(quilt.focusMapBytes), quilt.views);
            if (settings.quiltCheck)
                std::printf(", %.1f KiB drawn alone", kib(quilt.aloneFocusMapBytes));
            std::printf("; assets %.1f KiB shared (%.1f KiB per view); quilt targets %.1f KiB per view\n",
                        kib(quilt.assetBytes), kib(quilt.assetBytes) / views, kib(quilt.targetBytes) / views);
        }
        std::printf("\nframe timings over %d frames:\n%s", result.frames, result.timingTable.c_str());
        return 0;
    } catch (const UsageError& error) {
        return lf::host::printToolError("lightfield-scene", error.what(), 2);
    } catch (const std::exception& error) {
        return lf::host::printToolError("lightfield-scene", error.what(), 1);
    }
}
