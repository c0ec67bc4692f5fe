#pragma once
// The end-to-end check of issue 6 (must-show 1): a captured light field (or its cooked .lfa) placed as a
// window proxy exactly where its grid was, rendered through the light field pass at every ground-truth pose
// of capture.json, and compared with the rasterised ground truth of the same pose (PSNR), per-pixel focus
// beside the fixed-focus blend.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lf::host {

struct PoseResult {
    std::string name;
    bool onPlane = false;
    double psnr = 0.0;      // the placement's focus mode (per-pixel)
    double psnrBlend = 0.0; // fixed-focus blend
    double milliseconds = 0.0;
};

struct EvaluationResult {
    std::vector<PoseResult> poses;
    float blendFocus = 0.0f; // disparity of the fixed-focus blend
    std::string device;
    std::string passDescription;
};

struct EvaluationSettings {
    std::filesystem::path captureFolder;             // holds capture.json
    std::optional<std::filesystem::path> asset;      // default: captureFolder/lightfield
    std::string focus = "live";                      // live | precomputed | hybrid
    std::optional<std::filesystem::path> saveFolder; // rendered views written here
};

EvaluationResult evaluateCapture(const EvaluationSettings& settings);

} // namespace lf::host
