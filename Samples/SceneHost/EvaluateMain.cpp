// lightfield-scene-eval: the in-scene evaluation (issue 11 item 5, issue 12 item 1; docs/scene-host.md). A
// glTF scene whose LF_light_field placements name their captured scene (`source`) is rendered along camera
// paths with the light fields drawn by the render-graph node and with the captured scenes rasterised in
// place; prints per-frame and per-path PSNR/SSIM over the pixels the proxies cover and those some grid view
// saw, the fixed-focus blend on the same pixels, the temporal error and the node's GPU time; writes JSON and
// PNG plots; exits 3 when a --require goal is missed.
#include "CommandLine/Command.hpp"
#include "Core/Error.hpp"
#include "Core/ProgressBar.hpp"
#include "EvaluationReport.hpp"
#include "Node/NodeTypes.hpp"
#include "Node/PassTimestamps.hpp"
#include "ToolError.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using lf::cli::Command;
using namespace lf::host;

struct EvaluationArguments {
    EvaluationSettings settings;
    std::string scene;
    int placement = 0;
    std::optional<std::string> json, plots, save, writePaths, video;
    std::vector<Requirement> requirements;
    bool prior = false, lod = false, comparePrior = false, compareLod = false, comparePrecomputed = false;
    bool history = false, compareHistory = false, compareLodSpacing = false, compareFootprint = false,
         compareViewDisparity = false;
    std::vector<int> compareScanPeriods;
    std::optional<double> historyWeight, historyMargin, lodBias;
    int priorSteps = 0;
    int footprintSamples = 0; // 0: the scene's or the node's
};

Command evaluationCommand(EvaluationArguments& a) {
    EvaluationSettings& s = a.settings;
    Command command(
        "lightfield-scene-eval", "the in-scene evaluation along camera paths",
        "Renders a scene along camera paths with its light fields drawn by the node and with their\n"
        "captured scenes rasterised in place (LF_light_field.source), and scores the node's frames over\n"
        "the pixels the proxies cover and those some grid view saw (docs/scene-host.md).");
    const auto asText = [](const std::string& text) {
        return text;
    };
    const auto asRequirement = [](const std::string& text) {
        try {
            return parseRequirement(text);
        } catch (const lf::Error& error) {
            throw lf::cli::UsageError(std::string("--require: ") + error.what());
        }
    };
    const auto asPeriod = [](const std::string& text) {
        const int period = std::atoi(text.c_str());
        if (period < 1 || period > 64 || std::to_string(period) != text)
            throw lf::cli::UsageError("--compare-scan-period: a whole number in 1..64, got '" + text + "'");
        return period;
    };
    command.argument("SCENE", a.scene, "glTF 2.0 scene whose placements name their source")
        .values("path", "NAME|FILE", s.paths, asText,
                "dolly, sweep, orbit, away (generated along --placement), camera (the scene's animated "
                "camera) or a "
                "JSON camera path; repeatable")
        .required()
        .size("size", "WxH", s.width, s.height, {16, 4096}, "frame size in px")
        .section("generated paths")
        .integer("placement", "N", a.placement, {0, 1 << 20}, "the placement generated paths follow")
        .number("fps", "F", s.fps, {0.01, 1000.0}, "frames per second of camera motion")
        .defaultText("the path's, else 24")
        .number("duration", "S", s.generated.duration, {0.0, 3600.0}, "seconds of camera motion of a path")
        .number("distance", "W", s.generated.distance, {0.01, 1000.0},
                "grid widths from the proxy of the sweep / orbit")
        .defaultText("1.5 / 3")
        .number("yfov", "DEG", s.generated.yfovDegrees, {1.0, 170.0}, "vertical field of view of a path")
        .section("node (issue 12)")
        .flag("temporal-prior", a.prior, "every placement's live and hybrid focus scans around its prior")
        .flag("lod", a.lod, "every placement samples its views' level-of-detail chain")
        .flag("colour-history", a.history, "every placement blends in its reprojected colour history")
        .number("history-weight", "W", a.historyWeight, {0.01, 1.0},
                "the current frame's share of the colour history's blend (temporal.historyCurrentWeight)")
        .number("history-margin", "M", a.historyMargin, {0.0, 1.0},
                "widen the views' colour box the history is clamped to (temporal.historyClampMargin)")
        .flag("compare-prior", a.comparePrior,
              "also measure each path with the temporal prior toggled (\"<path> [prior]\"), interleaved")
        .flag("compare-lod", a.compareLod,
              "also measure each path with level of detail toggled (\"<path> [lod]\"), interleaved")
        .integer(
            "prior-steps", "N", a.priorSteps, {0, 16},
            "± hypotheses the temporal prior's narrow scan covers (temporal.steps; 0: the node's default)")
        .values(
            "compare-scan-period", "N", a.compareScanPeriods, asPeriod,
            "also measure each path with the temporal prior's tiles taking turns for the narrow scan over "
            "N frames (\"<path> [prior, scan period N]\", temporal.scanPeriod; 1: every frame), "
            "interleaved; repeatable")
        .number("lod-bias", "L", a.lodBias, {-2.0, 4.0},
                "add L to every view sample's level of detail (NodeSettings::levelBias; > 0 blurrier)")
        .flag("compare-lod-spacing", a.compareLodSpacing,
              "also measure each path with the focus scan's hypotheses at full spacing on every level "
              "(\"<path> [no lod spacing]\", NodeSettings::levelSpacing), interleaved")
        .flag("compare-history", a.compareHistory,
              "also measure each path with the colour history toggled (\"<path> [history]\"), interleaved")
        .integer("footprint-samples", "N", a.footprintSamples, {1, 16},
                 "rays per pixel in every placement's composite: 1, 4 or 16 (NodeSettings::footprintSamples)")
        .flag("compare-footprint", a.compareFootprint,
              "also measure each path with one ray a pixel in the composite (\"<path> [one ray]\", "
              "NodeSettings::footprintSamples 1), interleaved")
        .flag(
            "compare-view-disparity", a.compareViewDisparity,
            "also measure each path without the assets' per-view disparity (\"<path> [no view disparity]\", "
            "NodeSettings::viewDisparityTolerance 0), interleaved")
        .flag("compare-precomputed", a.comparePrecomputed,
              "also measure each path with every placement's precomputed focus (\"<path> [precomputed]\")")
        .section("ground truth")
        .integer("supersample", "N", s.supersample, {1, 16},
                 "render the truth at N x N samples a pixel (where it has converged)")
        .defaultText("8")
        .section("cost")
        .integer("timing-runs", "N", s.timingRuns, {1, 100},
                 "draw the node N times along each path (a fresh node each time); a frame's GPU time is its "
                 "least")
        .flag("pass-times", s.passTimes,
              "GPU timestamps between the node's passes: ms per pass and frame in the table and the JSON "
              "(also LF_NODE_PASS_TIMES=1)")
        .section("output")
        .outputFile("json", a.json, "every frame's figures and each path's summary as JSON")
        .text("plots", "DIR", a.plots, "DIR/<path>.png: PSNR, temporal error and GPU time along each path")
        .text("save", "DIR", a.save, "DIR/<path>/frame_NNNN.png: node | blend | truth | masks | error")
        .text("write-paths", "DIR", a.writePaths, "DIR/<path>.json: each keyed path as a camera path file")
        .text("video", "DIR", a.video, "DIR/<path>.mp4: the measured variants' node frames side by side")
        .values("require", "NAME>=V|NAME<=V", a.requirements, asRequirement,
                "a goal on every path's summary (exit 3 when missed); repeatable")
        .check([&a] {
            PassOptions base;
            if (a.prior)
                base.temporalPrior = true;
            if (a.lod)
                base.levelOfDetail = true;
            if (a.history)
                base.colourHistory = true;
            if (a.historyWeight)
                base.historyCurrentWeight = float(*a.historyWeight);
            if (a.historyMargin)
                base.historyClampMargin = float(*a.historyMargin);
            if (a.lodBias)
                base.levelBias = float(*a.lodBias);
            if (a.priorSteps > 0)
                base.priorSteps = a.priorSteps;
            if (a.footprintSamples != 0 && !lf::node::validFootprintSamples(a.footprintSamples))
                throw lf::cli::UsageError("--footprint-samples: 1, 4 or 16, got " +
                                          std::to_string(a.footprintSamples));
            if (a.footprintSamples > 0)
                base.footprintSamples = a.footprintSamples;
            a.settings.variants = {{"", base}};
            if (a.comparePrior) {
                PassOptions other = base;
                other.temporalPrior = !a.prior;
                a.settings.variants.push_back({a.prior ? "no prior" : "prior", other});
            }
            for (const int period : a.compareScanPeriods) {
                PassOptions other = base;
                other.temporalPrior = true;
                other.priorScanPeriod = period;
                a.settings.variants.push_back({"prior, scan period " + std::to_string(period), other});
            }
            if (a.compareLod) {
                PassOptions other = base;
                other.levelOfDetail = !a.lod;
                a.settings.variants.push_back({a.lod ? "no lod" : "lod", other});
            }
            if (a.compareLodSpacing) {
                PassOptions other = base;
                other.levelSpacing = false;
                a.settings.variants.push_back({"no lod spacing", other});
            }
            if (a.compareHistory) {
                PassOptions other = base;
                other.colourHistory = !a.history;
                a.settings.variants.push_back({a.history ? "no history" : "history", other});
            }
            if (a.compareFootprint) {
                PassOptions other = base;
                other.footprintSamples = 1;
                a.settings.variants.push_back({"one ray", other});
            }
            if (a.compareViewDisparity) {
                PassOptions other = base;
                other.viewDisparityTolerance = 0.0f;
                a.settings.variants.push_back({"no view disparity", other});
            }
            if (a.comparePrecomputed) {
                PassOptions other = base;
                other.focus = lf::scene::FocusMode::Precomputed;
                a.settings.variants.push_back({"precomputed", other});
            }
            a.settings.passTimes = a.settings.passTimes || lf::node::passTimesRequestedByEnvironment();
            a.settings.scene = a.scene;
            a.settings.anchor = std::size_t(a.placement);
            if (a.save)
                a.settings.saveFolder = *a.save;
            if (a.writePaths)
                a.settings.writePaths = *a.writePaths;
            if (a.video)
                a.settings.videoFolder = *a.video;
        });
    return command;
}

} // namespace

int main(int argc, char** argv) {
    try {
        EvaluationArguments arguments;
        if (!evaluationCommand(arguments).parse(std::vector<std::string>(argv + 1, argv + argc)))
            return 0;
        EvaluationResult result;
        {
            lf::ProgressBar bar("evaluating");
            result = evaluateScene(arguments.settings, bar.callback());
        }
        std::printf("%s: %s on %s, %dx%d, truth at %dx%d samples a pixel%s\n", result.scene.c_str(),
                    result.lightFields.c_str(), result.device.c_str(), result.width, result.height,
                    result.supersample, result.supersample,
                    result.seenDecided ? "" : " (no capture: 'seen' figures are not decided)");
        std::fputs(evaluationTable(result).c_str(), stdout);
        const std::vector<RequirementResult> checked = checkRequirements(result, arguments.requirements);
        bool allMet = true;
        for (const RequirementResult& r : checked) {
            std::printf("goal %-36s on %-10s measured %10.4g  %s\n", r.requirement.text.c_str(),
                        r.path.c_str(), r.measured, r.met ? "met" : "MISSED");
            allMet = allMet && r.met;
        }
        if (arguments.json)
            writeEvaluationJson(*arguments.json, result, checked);
        if (arguments.plots) {
            std::filesystem::create_directories(*arguments.plots);
            for (const PathResult& path : result.paths)
                writeEvaluationPlot(std::filesystem::path(*arguments.plots) / (path.name + ".png"), path);
        }
        if (result.validationMessages)
            std::printf("validation messages: %u\n", result.validationMessages);
        return allMet ? 0 : 3;
    } catch (const lf::cli::UsageError& error) {
        return printToolError("lightfield-scene-eval", error.what(), 2);
    } catch (const std::exception& error) {
        return printToolError("lightfield-scene-eval", error.what(), 1);
    }
}
