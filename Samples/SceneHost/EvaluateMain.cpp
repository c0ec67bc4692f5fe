// lightfield-scene-eval: issue 6's end-to-end check. The light field captured by `lightfield capture` (or
// its cooked .lfa) is placed as a window proxy where its grid was and rendered through the render-graph
// node at every ground-truth pose of capture.json; prints PSNR against the rasterised ground truth, per
// pixel focus beside the fixed-focus blend, and the goals (on the plane >= 35 dB, off it >= 30 dB).
#include "CaptureEvaluation.hpp"
#include "CommandLine/Command.hpp"
#include "Core/ImageIO.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

int main(int argc, char** argv) {
    try {
        lf::host::EvaluationSettings settings;
        std::string captureFolder;
        std::optional<std::string> json;
        lf::cli::Command command(
            "lightfield-scene-eval", "issue 6's end-to-end check",
            "Renders a captured light field through a window proxy at the capture's ground-truth\n"
            "poses and prints PSNR against them (issue 6, docs/capture.md).");
        command.argument("CAPTURE_DIR", captureFolder, "output of `lightfield capture` (holds capture.json)")
            .text("asset", "PATH", settings.asset, "the asset to place: a .lfa or a folder")
            .defaultText("CAPTURE_DIR/lightfield")
            .text("focus", "live|precomputed|hybrid", settings.focus, "the window's focus mode")
            .outputFile("json", json, "results as JSON")
            .text("save", "DIR", settings.saveFolder, "write the rendered views there");
        if (!command.parse(std::vector<std::string>(argv + 1, argv + argc))) {
            return 0;
        }
        settings.captureFolder = captureFolder;
        const lf::host::EvaluationResult result = lf::host::evaluateCapture(settings);
        std::printf("device %s; light fields: %s; blend at d = %.4g px (the capture distance)\n",
                    result.device.c_str(), result.passDescription.c_str(), double(result.blendFocus));
        std::printf("%-14s %-9s %12s %12s %10s %6s\n", "pose", "plane", "PSNR dB", "blend dB", "ms", "goal");
        bool allMet = true;
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& pose : result.poses) {
            const double goal = pose.onPlane ? 35.0 : 30.0;
            const bool met = pose.psnr >= goal;
            allMet = allMet && met;
            std::printf("%-14s %-9s %12.2f %12.2f %10.1f %6s\n", pose.name.c_str(),
                        pose.onPlane ? "on" : "off", pose.psnr, pose.psnrBlend, pose.milliseconds,
                        met ? "met" : "MISSED");
            rows.push_back({{"pose", pose.name},
                            {"on_plane", pose.onPlane},
                            {"psnr_db", pose.psnr},
                            {"blend_psnr_db", pose.psnrBlend},
                            {"goal_db", goal},
                            {"met", met},
                            {"ms", pose.milliseconds}});
        }
        if (const auto& file = json) {
            const std::string text = nlohmann::json{{"device", result.device},
                                                    {"focus", settings.focus},
                                                    {"blend_focus_px", result.blendFocus},
                                                    {"poses", rows},
                                                    {"all_met", allMet}}
                                         .dump(2) +
                                     "\n";
            lf::writeTextFileAtomically(*file, text);
        }
        return allMet ? 0 : 3;
    } catch (const lf::cli::UsageError& error) {
        std::fprintf(stderr, "lightfield-scene-eval: error: %s\n", error.what());
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "lightfield-scene-eval: error: %s\n", error.what());
        return 1;
    }
}
