// lightfield-scene: the glTF sample scene host (docs/scene-host.md). Renders a glTF scene headless with the
// project's rasteriser, draws the light fields it places through the render-graph node, and writes PNG
// stills and an MP4, printing per-stage frame timings.
#include "Core/Error.hpp"
#include "SceneHost.hpp"
#include "ToolError.hpp"
#include "Tools/ArgumentParser.hpp"
#include "Tools/ValueParsing.hpp"

#include <cstdio>
#include <sstream>
#include <tuple>

namespace {

using lf::tools::ArgumentParser;
using lf::tools::UsageError;

ArgumentParser hostParser() {
    ArgumentParser parser("lightfield-scene", "SCENE.gltf|.glb --out DIR [options]",
                          "Renders a glTF 2.0 scene headless (lavapipe or a GPU) with its LF_light_field\n"
                          "placements, writes PNG stills and an MP4, and prints per-stage frame timings.");
    parser.positional("SCENE", "glTF 2.0 scene (.gltf or .glb)")
        .option("out", "DIR", "output folder")
        .option("size", "WxH", "frame size in px, even (default 320x180)")
        .option("frames", "N", "frames over the camera's animation or path (default 48)")
        .option("fps", "N", "video frame rate (default 24)")
        .section("camera")
        .option("camera", "NAME", "camera node (default: the first camera node)")
        .option("animation", "N", "animation to play (default: the first that moves the camera)")
        .option("camera-path", "FILE", "a JSON camera path instead of a glTF camera (docs/scene-host.md)")
        .section("output")
        .option("stills", "LIST", "comma-separated frame indices written as frame_NNNN.png")
        .flag("all-frames", "write every frame as PNG")
        .option("video", "FILE", "the MP4 (default OUT/<scene>.mp4)")
        .flag("no-video", "write no MP4")
        .option("video-codec", "auto|h264|mpeg4", "H.264 (libx264) when present, else MPEG-4 (default auto)")
        .option("timings-json", "FILE", "per-stage timings of every frame as JSON")
        .flag("no-light-fields", "draw only the opaque scene");
    return parser;
}

lf::host::HostSettings parseSettings(const std::vector<std::string>& arguments, bool& help) {
    const ArgumentParser parser = hostParser();
    const lf::tools::ParsedArguments parsed = parser.parse(arguments);
    help = parsed.helpRequested;
    lf::host::HostSettings settings;
    if (help) {
        std::fputs(parser.help().c_str(), stdout);
        return settings;
    }
    settings.scene = parsed.positionals[0];
    const auto out = parsed.value("out");
    if (!out)
        throw UsageError("lightfield-scene needs --out DIR");
    settings.out = *out;
    if (const auto text = parsed.value("size")) {
        std::tie(settings.width, settings.height) = lf::tools::parseSize("size", *text, 8192);
        if (settings.width % 2 || settings.height % 2)
            throw UsageError("--size must be even in both sides (4:2:0 video), got '" + *text + "'");
    }
    if (const auto text = parsed.value("frames"))
        settings.frames = lf::tools::parseInt("frames", *text, 1, 100000);
    if (const auto text = parsed.value("fps"))
        settings.fps = lf::tools::parseInt("fps", *text, 1, 240);
    if (const auto text = parsed.value("camera"))
        settings.cameraNode = *text;
    if (const auto text = parsed.value("animation"))
        settings.animation = lf::tools::parseInt("animation", *text, 0, 1 << 20);
    if (const auto text = parsed.value("camera-path"))
        settings.cameraPath = *text;
    if (const auto text = parsed.value("stills")) {
        std::stringstream stream(*text);
        std::string item;
        while (std::getline(stream, item, ','))
            settings.stills.push_back(lf::tools::parseInt("stills", item, 0, 100000));
    }
    settings.allFrames = parsed.has("all-frames");
    if (const auto text = parsed.value("video"))
        settings.video = *text;
    settings.noVideo = parsed.has("no-video");
    if (const auto text = parsed.value("video-codec")) {
        lf::tools::parseChoice("video-codec", *text, "auto|h264|mpeg4");
        settings.videoCodec = *text;
    }
    if (const auto text = parsed.value("timings-json"))
        settings.timingsJson = *text;
    settings.lightFields = !parsed.has("no-light-fields");
    return settings;
}

} // namespace

int main(int argc, char** argv) {
    try {
        bool help = false;
        const lf::host::HostSettings settings =
            parseSettings(std::vector<std::string>(argv + 1, argv + argc), help);
        if (help)
            return 0;
        const lf::host::HostResult result = lf::host::runHost(settings);
        std::printf("rendered %d frames of %dx%d on %s; light fields: %s\n", result.frames, settings.width,
                    settings.height, result.deviceName.c_str(), result.lightFields.c_str());
        if (!result.video.empty())
            std::printf("video: %s (%s, %d fps)\n", result.video.string().c_str(), result.videoCodec.c_str(),
                        settings.fps);
        for (const auto& still : result.stills)
            std::printf("still: %s\n", still.string().c_str());
        std::printf("\nframe timings over %d frames:\n%s", result.frames, result.timingTable.c_str());
        return 0;
    } catch (const UsageError& error) {
        return lf::host::printToolError("lightfield-scene", error.what(), 2);
    } catch (const std::exception& error) {
        return lf::host::printToolError("lightfield-scene", error.what(), 1);
    }
}
