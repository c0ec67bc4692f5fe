// lightfield-scene-eval: the in-scene evaluation (issue 11 item 5, issue 12 item 1; docs/scene-host.md). A
// glTF scene whose LF_light_field placements name their captured scene (`source`) is rendered along camera
// paths with the light fields drawn by the render-graph node and with the captured scenes rasterised in
// place; prints per-frame and per-path PSNR/SSIM over the pixels the proxies cover and those some grid view
// saw, the fixed-focus blend on the same pixels, the temporal error and the node's GPU time; writes JSON and
// PNG plots; exits 3 when a --require goal is missed.
#include "Core/Error.hpp"
#include "EvaluationReport.hpp"
#include "ToolError.hpp"
#include "Tools/ArgumentParser.hpp"
#include "Tools/ProgressBar.hpp"
#include "Tools/ValueParsing.hpp"

#include <cstdio>
#include <tuple>

namespace {

using lf::tools::ArgumentParser;

ArgumentParser evaluationParser() {
    ArgumentParser parser(
        "lightfield-scene-eval", "SCENE.gltf --path PATH [--path PATH ...] [options]",
        "Renders a scene along camera paths with its light fields drawn by the node and with their\n"
        "captured scenes rasterised in place (LF_light_field.source), and scores the node's frames over\n"
        "the pixels the proxies cover and those some grid view saw (docs/scene-host.md).");
    parser.positional("SCENE", "glTF 2.0 scene whose placements name their source")
        .option(
            "path", "NAME|FILE",
            "dolly, sweep, orbit (generated along --placement), camera (the scene's animated camera) or a "
            "JSON camera path; repeatable",
            true)
        .option("size", "WxH", "frame size in px (default 128x128)")
        .section("generated paths")
        .option("placement", "N", "the placement generated paths follow (default 0)")
        .option("fps", "F", "frames per second of camera motion (default: the path's, else 24)")
        .option("duration", "S", "seconds of camera motion of a generated path (default 4)")
        .option("distance", "W", "grid widths from the proxy of the sweep / orbit (default 1.5 / 3)")
        .option("yfov", "DEG", "vertical field of view of a generated path (default 40)")
        .section("ground truth")
        .option("supersample", "N", "render the truth at N x N samples a pixel (default: the capture's)")
        .section("output")
        .option("json", "FILE", "every frame's figures and each path's summary as JSON")
        .option("plots", "DIR", "DIR/<path>.png: PSNR, temporal error and GPU time along each path")
        .option("save", "DIR", "DIR/<path>/frame_NNNN.png: node | blend | truth | masks | error, every frame")
        .option("write-paths", "DIR", "DIR/<path>.json: each keyed path as a camera path file")
        .option("require", "NAME>=V|NAME<=V",
                "a goal on every path's summary (exit 3 when missed); repeatable", true);
    return parser;
}

} // namespace

int main(int argc, char** argv) {
    using namespace lf::host;
    try {
        const ArgumentParser parser = evaluationParser();
        const auto parsed = parser.parse(std::vector<std::string>(argv + 1, argv + argc));
        if (parsed.helpRequested) {
            std::fputs(parser.help().c_str(), stdout);
            return 0;
        }
        EvaluationSettings settings;
        settings.scene = parsed.positionals[0];
        settings.paths = parsed.values("path");
        if (settings.paths.empty())
            throw lf::tools::UsageError("lightfield-scene-eval needs at least one --path");
        if (const auto text = parsed.value("size"))
            std::tie(settings.width, settings.height) = lf::tools::parseSize("size", *text, 4096);
        if (const auto text = parsed.value("placement"))
            settings.anchor = std::size_t(lf::tools::parseInt("placement", *text, 0, 1 << 20));
        if (const auto text = parsed.value("fps"))
            settings.fps = lf::tools::parseFloat("fps", *text, 0.01f, 1000.0f);
        if (const auto text = parsed.value("duration"))
            settings.generated.duration = lf::tools::parseFloat("duration", *text, 0.0f, 3600.0f);
        if (const auto text = parsed.value("distance"))
            settings.generated.distance = lf::tools::parseFloat("distance", *text, 0.01f, 1000.0f);
        if (const auto text = parsed.value("yfov"))
            settings.generated.yfovDegrees = lf::tools::parseFloat("yfov", *text, 1.0f, 170.0f);
        if (const auto text = parsed.value("supersample"))
            settings.supersample = lf::tools::parseInt("supersample", *text, 1, 8);
        if (const auto text = parsed.value("save"))
            settings.saveFolder = *text;
        if (const auto text = parsed.value("write-paths"))
            settings.writePaths = *text;
        std::vector<Requirement> requirements;
        for (const std::string& text : parsed.values("require"))
            requirements.push_back(parseRequirement(text));

        EvaluationResult result;
        {
            lf::tools::ProgressBar bar("evaluating");
            result = evaluateScene(settings, bar.callback());
        }
        std::printf("%s: %s on %s, %dx%d, truth at %dx%d samples a pixel%s\n", result.scene.c_str(),
                    result.lightFields.c_str(), result.device.c_str(), result.width, result.height,
                    result.supersample, result.supersample,
                    result.seenDecided ? "" : " (no capture: 'seen' figures are not decided)");
        std::fputs(evaluationTable(result).c_str(), stdout);
        const std::vector<RequirementResult> checked = checkRequirements(result, requirements);
        bool allMet = true;
        for (const RequirementResult& r : checked) {
            std::printf("goal %-36s on %-10s measured %10.4g  %s\n", r.requirement.text.c_str(),
                        r.path.c_str(), r.measured, r.met ? "met" : "MISSED");
            allMet = allMet && r.met;
        }
        if (const auto file = parsed.value("json")) {
            if (const auto parent = std::filesystem::path(*file).parent_path(); !parent.empty())
                std::filesystem::create_directories(parent);
            writeEvaluationJson(*file, result, checked);
        }
        if (const auto folder = parsed.value("plots")) {
            std::filesystem::create_directories(*folder);
            for (const PathResult& path : result.paths)
                writeEvaluationPlot(std::filesystem::path(*folder) / (path.name + ".png"), path);
        }
        if (result.validationMessages)
            std::printf("validation messages: %u\n", result.validationMessages);
        return allMet ? 0 : 3;
    } catch (const lf::tools::UsageError& error) {
        return lf::host::printToolError("lightfield-scene-eval", error.what(), 2);
    } catch (const std::exception& error) {
        return lf::host::printToolError("lightfield-scene-eval", error.what(), 1);
    }
}
