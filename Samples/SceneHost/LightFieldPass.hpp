#pragma once
// The seam between the host's opaque pass and the light fields the scene places (LF_light_field): after the
// opaque geometry is recorded, the host hands its frame's command buffer, targets and camera to this pass,
// which draws every placed light field depth-tested against the scene. The implementation goes through the
// render-graph node's public API only (NodeLightFieldPass.cpp).
#include "Core/Grid.hpp"
#include "Node/NodeTypes.hpp"
#include "Scene/Camera.hpp"
#include "Scene/RenderTarget.hpp"
#include "Scene/SceneModel.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lf::gpu {
class Context;
}

namespace lf::host {

struct FrameInfo {
    std::uint64_t frame = 0;          // the host's frame number (increasing)
    std::uint64_t completedFrame = 0; // every frame <= this one has finished on the GPU
};

// A placement as the pass draws it: what the in-scene evaluation needs to put the ground truth and the
// masks exactly where the light field is.
struct DrawnPlacement {
    std::size_t placement = 0;    // index into Scene::lightFields
    glm::mat4 assetToWorld{1.0f}; // the instance's model matrix at the world matrices given
    GridMetadata grid;            // the asset's
    FocusRange range;             // the asset's focus range
    bool box = false;
    glm::vec3 proxyMin{0.0f}; // the proxy in the asset frame: the window quad (z = 0) or the box,
    glm::vec3 proxyMax{0.0f}; // margins included, as the node intersects it
};

// One camera of a frame drawn by several (a multi-view display's quilt: each camera a viewport, its tile).
struct PassCamera {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    VkRect2D viewport{{0, 0}, {0, 0}}; // inside the targets; a zero size means the whole extent
};

// Device memory a pass holds, bytes (issue 14 item 4: memory per view of a quilt).
struct PassMemory {
    std::uint64_t assets = 0;    // the assets' views, levels and cell maps: shared by every camera
    std::uint64_t focusMaps = 0; // the instances' per-camera focus maps (node::InstanceMemory), summed
};

class LightFieldPass {
public:
    virtual ~LightFieldPass() = default;
    // Records into `cmd` after the opaque pass. The colour and depth targets are in the states
    // scene/RenderTarget.hpp describes and must be left in them.
    void record(VkCommandBuffer cmd, scene::RenderTarget& target, const scene::Camera& camera,
                const std::vector<glm::mat4>& world, const FrameInfo& frame);
    // The same for 1..100 cameras in one node execute, each drawing into its viewport of targets of
    // `extent` (kColourFormat and kDepthFormat, in those states).
    virtual void recordViews(VkCommandBuffer cmd, VkImageView colour, VkImageView depth, VkExtent2D extent,
                             std::span<const PassCamera> cameras, const std::vector<glm::mat4>& world,
                             const FrameInfo& frame) = 0;
    virtual std::size_t instanceCount() const = 0;
    // Every placement as drawn at the node matrices `world`.
    virtual std::vector<DrawnPlacement> placements(const std::vector<glm::mat4>& world) const = 0;
    virtual std::string description() const = 0;
    // The GPU time of `frame`'s light field passes, once it completed (PassOptions::passTimestamps or
    // LF_NODE_PASS_TIMES=1; until the pass records the next frame); nullopt when not measured.
    virtual std::optional<node::PassTimes> passTimes(std::uint64_t frame) const = 0;
    // What the node holds now (per-camera state exists for every camera index it has drawn).
    virtual PassMemory memory() const = 0;
};

struct PassOptions {
    // Per placement (Scene::lightFields order): draw it at this one disparity (the fixed-focus blend the
    // per-pixel focus is compared with) instead of its focus mode. Empty: every placement's own mode.
    std::vector<float> fixedFocus;
    // Issue 12, for every placement whatever its options say: the temporal prior of the live and hybrid
    // focus (InstanceDesc::temporalPrior) and the views' level of detail (AssetOptions::levelOfDetail).
    std::optional<bool> temporalPrior;
    std::optional<bool> levelOfDetail;
    std::optional<bool> colourHistory;           // InstanceDesc::colourHistory
    std::optional<float> historyCurrentWeight;   // NodeSettings::temporal.historyCurrentWeight
    std::optional<float> historyClampMargin;     // NodeSettings::temporal.historyClampMargin
    std::optional<int> priorSteps;               // NodeSettings::temporal.steps
    std::optional<int> priorScanPeriod;          // NodeSettings::temporal.scanPeriod
    std::optional<bool> levelSpacing;            // NodeSettings::levelSpacing
    std::optional<float> levelBias;              // NodeSettings::levelBias
    std::optional<int> footprintSamples;         // NodeSettings::footprintSamples
    std::optional<float> viewDisparityTolerance; // NodeSettings::viewDisparityTolerance (0: off)
    std::optional<scene::FocusMode> focus;       // every placement's focus mode
    // GPU timestamps between the node's passes (NodeSettings::passTimestamps); also on with
    // LF_NODE_PASS_TIMES=1 in the environment.
    bool passTimestamps = false;

    bool operator==(const PassOptions&) const = default;
};

// Loads every asset the scene places and prepares their instances. Errors name the glTF file and the
// placement's field ("gallery.gltf: nodes[12].extensions.LF_light_field.asset: ...").
std::unique_ptr<LightFieldPass> createLightFieldPass(gpu::Context& context, const scene::Scene& scene,
                                                     const PassOptions& options = {});

} // namespace lf::host
