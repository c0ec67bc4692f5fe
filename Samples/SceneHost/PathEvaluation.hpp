#pragma once
// The in-scene evaluation (issue 11 item 5, issue 12 item 1; docs/scene-host.md): a scene rendered along
// camera paths twice per frame, with its light field placements drawn by the render-graph node (as the host
// draws them, and once more as the fixed-focus blend) and with each placement's captured scene rasterised in
// place (InSceneTruth). Every metric is taken over the pixels the proxies cover, or those some grid view saw,
// never over the whole frame.
#include "Core/Progress.hpp"
#include "GeneratedPaths.hpp"
#include "Gpu/Context.hpp"
#include "LightFieldPass.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lf::host {

struct EvaluationSettings {
    std::filesystem::path scene;
    // Each: a generated path (dolly, sweep, orbit, away) along placement `anchor`, "camera" (the scene's
    // animated glTF camera), or a JSON camera path file.
    std::vector<std::string> paths;
    std::size_t anchor = 0; // the placement generated paths are relative to
    GeneratedPathSettings generated;
    std::optional<float> fps; // frames per second of camera motion; default: the path's, else 24
    int width = 128;
    int height = 128;
    int supersample = 0;                             // of the ground truth; 0: InSceneTruth's default (8)
    std::optional<std::filesystem::path> saveFolder; // every frame as PNG: node, blend, truth, masks, error
    std::optional<std::filesystem::path> writePaths; // each path's keys as JSON camera paths
    // DIR/<path>.mp4: the variants' node frames side by side, in the variants' order (issue 12 must-show 5)
    std::optional<std::filesystem::path> videoFolder;
    // Runs of the node along each path for its GPU time: a frame's time is its least over the runs (the first
    // run is the one scored; the others draw the node alone).
    int timingRuns = 1;
    // GPU timestamps between the node's passes (PassOptions::passTimestamps) for every variant: each frame
    // reports them beside its GPU time (from the same run as that time).
    bool passTimes = false;
    gpu::ContextOptions device;
    // The node configurations measured, interleaved frame by frame on the same path (issue 12: ratios in one
    // run); each gives its own path result, named "<path>" for the first and "<path> [label]" for the rest.
    struct Variant {
        std::string label;
        PassOptions options;
    };
    std::vector<Variant> variants{Variant{}};
};

// One frame's figures. Values that have no pixels to be taken over are NaN (JSON null).
struct FrameMetrics {
    int index = 0;
    float time = 0.0f;
    glm::vec3 position{0.0f};
    std::size_t pixels = 0;  // of the frame
    std::size_t covered = 0; // pixels a proxy covers
    std::size_t seen = 0;    // of those, whose truth some grid view saw
    double psnrCovered = 0.0, ssimCovered = 0.0;
    double psnrSeen = 0.0, ssimSeen = 0.0;
    double blendPsnrCovered = 0.0, blendSsimCovered = 0.0;
    double blendPsnrSeen = 0.0, blendSsimSeen = 0.0;
    std::size_t seenOff = 0;    // seen pixels where some channel is off by more than 0.1
    double temporal = 0.0;      // issue 12: over pixels covered in this frame and the previous one
    double temporalSeen = 0.0;  // the same over pixels seen in both
    double blendTemporal = 0.0; // the fixed-focus blend's, over the covered pixels
    double gpuMs = 0.0;         // the node's commands (timestamps around execute), least over timing runs
    double blendGpuMs = 0.0;
    std::optional<node::PassTimes> passes; // of the run gpuMs is from (EvaluationSettings::passTimes)
    double coverage() const { return pixels ? double(covered) / double(pixels) : 0.0; }
    double msPerCoveredMegapixel() const;
};

struct PathResult {
    std::string name;
    float fps = 24.0f;
    std::vector<FrameMetrics> frames;
};

struct EvaluationResult {
    std::string device;
    std::string scene;
    std::string lightFields; // what the pass drew
    int width = 0;
    int height = 0;
    int supersample = 0;
    bool seenDecided = false;      // every placement has a capture to decide the seen pixels
    std::vector<float> blendFocus; // per placement, the blend's disparity
    std::vector<PathResult> paths;
    std::uint32_t validationMessages = 0;
};

// `progress` is called after every frame (frames done, frames in all paths).
EvaluationResult evaluateScene(const EvaluationSettings& settings, const ProgressCallback& progress = {});

} // namespace lf::host
