#pragma once
// Vocabulary of the render-graph node (DESIGN §3): proxies, focus modes, instances, resource declarations,
// compile and execute parameters. Plain structs; the node's behaviour is in LightFieldNode.
#include "Gpu/VulkanFunctions.hpp"
#include "Node/CameraMath.hpp"
#include "Render/FocusSettings.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lf::node {

class NodeAsset;

enum class ProxyKind {
    Window, // a quad on the camera plane spanning the grid: the scene is seen through it
    Box,    // the content inside a box whose front face is the window
};

enum class FocusMode {
    Live,        // a per-pixel focus scan every frame
    Precomputed, // the asset's per-cell focus maps reprojected along each ray
    Hybrid,      // the precomputed value refined by a narrow live scan
};

// The depth an instance writes, so the host's geometry composites with it through the depth test.
enum class DepthMode {
    Exact, // the chosen point's depth, clamped inside the host's depth range (content beyond the far plane or
           // before the near plane stays drawn, just inside the range)
    Proxy, // the proxy surface's depth where the ray enters it (the window plane, the box's face), clamped
    None,  // a backdrop: no depth written, drawn only where the host drew nothing (behind all its geometry)
};

// What rays that meet the plane outside the grid, or samples that leave a view, show.
struct EdgeOptions {
    float marginCells = 0.0f; // the window quad / box extends this many grid cells beyond the outer views
    float fadeCells = 0.0f;   // fade to transparent over this many cells outside the grid; 0 = clamp
    float viewFadePixels =
        0.0f; // a view hands its weight to views that saw the point over this many px inside its
              // image border (at least 1: a view never stretches its edge texels)
};

struct InstanceDesc {
    std::shared_ptr<NodeAsset> asset; // shared by every instance that shows it
    ProxyKind proxy = ProxyKind::Window;
    FocusMode focus = FocusMode::Live;
    glm::mat4 model{1.0f}; // asset space -> host world space
    float mapScale = 1.0f; // target px per focus-map texel (1 = full resolution; 2, 4: coarser, cheaper)
    EdgeOptions edges;
    float boxDepth = 0.0f; // m behind the plane; 0 = the depth of the far end of the asset's focus range
    // Live and hybrid focus: scan around the previous frame's focus, reprojected (NodeSettings::temporal,
    // docs/node.md "Temporal prior"), instead of scanning the whole range every frame. Precomputed focus
    // has no scan to narrow and is unaffected.
    bool temporalPrior = false;
    // Every focus mode: the colour shown in the previous frame, reprojected through the chosen point, blended
    // into this frame's (TAA-style, clamped to the views' colours; NodeSettings::temporal, docs/node.md
    // "Colour history"). Needs the device feature fragmentStoresAndAtomics (gpu::deviceRequirements lists
    // it).
    bool colourHistory = false;
    DepthMode depth = DepthMode::Exact;
};

using InstanceId = std::uint32_t;

// Cameras one execute draws: a stereo pair, or the views of a multi-view display (a quilt's tiles: each
// camera a viewport of one target, or its own target). Each camera has its own focus maps per instance; the
// views of an asset are shared by all of them.
inline constexpr std::uint32_t kMaxCameras = 100;

// What a host must provide before it creates its device.
struct NodeRequirements {
    std::uint32_t apiVersion = VK_API_VERSION_1_1;
    std::vector<const char*> instanceExtensions; // none
    std::vector<const char*> deviceExtensions;   // none
    VkQueueFlags queueFlags =
        VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT; // of the queue execute records for
    // No device feature is required; the optional ones of gpu::deviceRequirements() are used when enabled.
};

enum class ResourceKind { ColourTarget, DepthTarget, CameraData };
enum class ResourceAccess { Read, Write, ReadWrite };

// One resource the node reads or writes, with the state it expects it in when execute's commands run (and
// leaves it in). Barriers into and out of that state are the host's.
struct ResourceDecl {
    std::string name;
    ResourceKind kind = ResourceKind::ColourTarget;
    ResourceAccess access = ResourceAccess::Read;
    VkFormat format = VK_FORMAT_UNDEFINED; // UNDEFINED: any (the one given to compile)
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags stages = 0;
    VkAccessFlags accessMask = 0;
    std::uint32_t minCount = 1; // cameras: 1 to kMaxCameras (a stereo pair, a quilt's views)
    std::uint32_t maxCount = 1;
};

struct CompileDesc {
    VkFormat colourFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    DepthConvention depth = DepthConvention::Standard;
};

// One camera of an execute and the targets it draws into. The cameras of an execute may share targets (a
// stereo pair side by side, a quilt's tiles: different viewports) or have their own.
struct ViewTarget {
    Camera camera;
    VkImageView colour = VK_NULL_HANDLE;
    VkImageView depth = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};           // of both targets
    VkRect2D viewport{{0, 0}, {0, 0}}; // inside the targets; a zero size means the whole extent
};

struct ExecuteContext {
    VkCommandBuffer commandBuffer = VK_NULL_HANDLE; // recording, outside a render pass
    std::uint64_t frame = 0;           // the host's number of the frame being recorded (increasing)
    std::uint64_t completedFrame = 0;  // every frame <= this one has finished on the GPU
    std::span<const ViewTarget> views; // 1 to kMaxCameras
    // A camera cut (a new shot, a teleport): the instances' temporal priors are dropped, so this frame is
    // exactly what a fresh node draws. Moves beyond NodeSettings::temporal's thresholds count as cuts too.
    bool cameraCut = false;
};

// The temporal prior (InstanceDesc::temporalPrior).
struct TemporalSettings {
    int steps = 2;      // ± hypotheses (of the live scan's spacing) scanned around the prior
    int iterations = 3; // fixed-point iterations of the reprojection
    // Where the narrow scan's minimum lies at its window's end: hypotheses followed down the cost beyond it
    // before the texel gets the full scan. 0: the full scan at once (a static camera then converges to the
    // full scan's map on 99.1 % of the resolved pixels, 97.8 % with 3; the steady frame costs 0.70x the full
    // scan instead of 0.51x on the window sweep: docs/benchmarks.md issue 12).
    int followSteps = 3;
    // A still camera (its rays, and the instance, as in the previous frame): the live scan's tiles of 8 x 8
    // texels take turns for the full scan, one in refreshPeriod of them a frame, and the others scan around
    // the previous frame's map before the filter chain, so after refreshPeriod still frames the map is the
    // full scan's on every texel (test). 0: off. A moving camera is unaffected.
    int refreshPeriod = 8;
    // The live scan around the prior: the map's 8 x 8-texel tiles take turns for the narrow scan, one in
    // scanPeriod of them a frame; off its turn a covered texel whose prior settled keeps that value (before
    // the filter chain) without a scan, where it went fewer than scanPeriod frames unscanned (docs/node.md
    // "Temporal prior"). 1: every texel scans around its prior every frame. 8, measured at 128²
    // (docs/benchmarks.md issue 12, seventh session): the steady frame 0.60x -> 0.44x the full scan's on the
    // window sweep, 0.50x -> 0.34x on the box orbit, seen PSNR within 0.1 dB of scanning every frame (2:
    // 0.56x, 0.40x).
    int scanPeriod = 8;
    float cutDistance = 0.25f; // a move beyond this fraction of the camera's distance to the grid is a cut
    float cutAngle = 0.35f;    // a turn of the view direction beyond this (radians, ~20°) is a cut
    // The colour history (InstanceDesc::colourHistory); its cuts are the prior's.
    float historyCurrentWeight = 0.2f; // the current frame's share of the blend (1: the history unused)
    // A history texel whose view depth differs more than this (relative) shows another surface: not used.
    float historyDepthTolerance = 0.05f;
    // The views' colour box the history is clamped to, widened by this. 0: at 128² any margin let the history
    // blur the window sweep's brick mortar (0.03: +14 % seen temporal error; 0.1: +33 %, −1.3 dB), although
    // at 48², where the views hold no such detail, 0.05-0.2 looked best (docs/benchmarks.md issue 12).
    float historyClampMargin = 0.0f;
};

struct NodeSettings {
    // The live scan, as the renderer's (every scan, metric, colour distance, edge mode, block, saddle/border,
    // filter chain; defaults the same but two). The node refuses what has no meaning per ray: the global
    // method, 16 views, depth of field, mapDivisor (InstanceDesc::mapScale) and the range
    // (AssetOptions::range). The first default that differs: bilinear resampling. The renderer draws the
    // views at their own scale, where Catmull-Rom gains 0.3-1.8 dB (docs/benchmarks.md, issue 13); the node
    // draws them at any scale, and with Catmull-Rom the window scene's dolly missed its in-scene goals
    // (lf_scene_eval_window: median 35.49 dB < 35.5, min 31.68 < 32), so it stays off until measured per
    // scale.
    // Issue 13's later renderer defaults (sub-step refinement, edge-aware taps, two medians) are the node's
    // too, measured in scene at 128^2 (docs/benchmarks.md "Issue 11: the box orbit"): the box orbit 25.86
    // / 19.78 dB median / min, 5.19 % off -> 26.63 / 21.63 dB, 4.78 %; the window dolly 36.82 / 33.09 dB,
    // +2.12 dB over the blend -> 37.41 / 33.28 dB, +2.37 dB; the sweep 37.34 / 36.65 -> 37.43 / 36.75 dB.
    // The renderer's 16 hypotheses are not the node's: its in-scene goals were measured with 32.
    FocusSettings focus = [] {
        FocusSettings f;
        f.hypotheses = 32;
        f.resampling = Resampling::Bilinear;
        return f;
    }();
    // Rays per target pixel in the composite, all at the pixel's focus: 4 (a 2 x 2 box over the pixel, each
    // sampling the views' level for half the pixel's footprint), or 1. 4 filters what one ray aliases where a
    // pixel spans several view texels, fine texture or a silhouette (docs/node.md "Footprint samples"): the
    // window's dolly +2.37 -> +3.84 dB over the blend, the box orbit 26.37 / 21.48 -> 26.83 / 21.83 dB, for
    // 1.15-1.30x the node's GPU time per frame on lavapipe (the composite's view reads x4; the focus pass is
    // unchanged). 1: the one ray a pixel the CPU reference renders. 16: a 4 x 4 box (each ray at a quarter of
    // the footprint) where the pixel has an edge, its four rays of a rotated grid alone where they agree; for
    // content seen minified with silhouettes, such as a box from its side (the bundled still-life box sets
    // it: its orbit's six CTest frames against an 8 x 8 supersampled truth, before session 10's outside-grid
    // focus rule, 37.91 / 31.33 dB, 1.28 % off -> 40.52 / 32.30 dB, 0.70 %; the window's dolly, which needs
    // no more than 4, 41.30 -> 40.07 dB; docs/node.md "Footprint samples").
    int footprintSamples = 4;
    // Assets that carry each view's own disparity (AssetSource::viewDisparityMaps: a captured folder's
    // depth/, a cooked .lfa's maps; docs/node.md "Per-view disparity"): each composite ray's focus is chosen
    // among the focus map's 3 x 3 values around the pixel and the ray's corner views' own surfaces by what
    // those views saw there (their own disparity within this many hypothesis steps: the nearest such surface
    // none saw through), and a corner view that saw something nearer gets no weight. 0: off, the focus map's
    // value (what assets without per-view disparity always get). 0..8. 0.5, measured on the box orbit at 128²
    // (docs/ benchmarks.md "Issue 11", session 8): 26.83 / 21.83 dB median / min, 4.21 % off -> 28.51 / 25.59
    // dB, 3.21 % (1: 28.56 / 25.20 dB, 3.34 %; 2: 27.44 / 24.12 dB).
    float viewDisparityTolerance = 0.5f;
    int hybridSteps = 2;          // hybrid: ± this many hypothesis steps around the precomputed value
    int fixedPointIterations = 4; // precomputed/hybrid: reprojection iterations
    // Assets with the views' level of detail (AssetOptions::levelOfDetail; docs/node.md "View level of
    // detail"): levelSpacing spaces the live scan's hypotheses by the level its texel samples (2^l base steps
    // at level l: a minified proxy scans fewer), levelBias is added to every sample's level (> 0: blurrier),
    // -2..4.
    bool levelSpacing = true;
    float levelBias = 0.0f;
    TemporalSettings temporal;
    // Write GPU timestamps around each pass (LightFieldNode::passTimes); off: no queries are recorded.
    // Hosts may turn it on from the environment (LF_NODE_PASS_TIMES=1, passTimesRequestedByEnvironment()).
    bool passTimestamps = false;
};

// The rays a pixel the composite draws (NodeSettings::footprintSamples): 1, 4 or 16. Every setter checks it.
constexpr bool validFootprintSamples(int samples) {
    return samples == 1 || samples == 4 || samples == 16;
}

// GPU time of one execute's passes, from timestamps between them (NodeSettings::passTimestamps;
// PassTimestamps).
struct PassTimes {
    double uploadMs = 0.0;    // views streamed in, with their coarse level
    double focusMs = 0.0;     // the focus passes of every item (the two below included)
    double coarseMs = 0.0;    //   of which the pyramid's coarse dispatches
    double priorMs = 0.0;     //   of which the scans around the temporal prior (both dispatches)
    double fallbackMs = 0.0;  //     of which the full scan of the texels the prior left (the fallback)
    double filterMs = 0.0;    // their filter chains
    double compositeMs = 0.0; // the composite render passes
    int items = 0;            // instances × cameras recorded (an instance that shows nothing is none)
    double totalMs() const { return uploadMs + focusMs + filterMs + compositeMs; }
};

// What the latest execute asked of the assets' views (all instances and cameras together).
struct FrameViewStats {
    int needed = 0;     // views the rays needed
    int uploaded = 0;   // of those, streamed in during the frame
    int prefetched = 0; // views expected next frame (from the camera motion) passed on to be decoded ahead
};

// Extra device memory of one instance, bytes (its focus maps, one pair per camera it was drawn for, and its
// colour history where it is on).
struct InstanceMemory {
    std::uint64_t focusMaps = 0;
    std::uint64_t colourHistory = 0; // two RGBA16F images of the viewport per camera, where it is on
    std::uint64_t total() const { return focusMaps + colourHistory; }
};

// Texture fetches per output pixel of one instance, from the passes' loop counts. Brute force and the
// pyramid (coarse hypotheses on a quarter of the texels, then ± refine steps) are exact away from the range's
// ends; the other scans stop early by the data, so their count (all N hypotheses) is an upper bound.
// Focus fetches are spread over mapScale² pixels.
struct FetchCounts {
    double focus = 0.0;     // focus pass (views and cell maps)
    double filter = 0.0;    // median passes (image loads)
    double composite = 0.0; // composite pass (views and focus map)
    double total() const { return focus + filter + composite; }
};
FetchCounts fetchesPerPixel(FocusMode mode, const NodeSettings& settings, float mapScale);

} // namespace lf::node
