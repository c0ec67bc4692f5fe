#pragma once
// The engine-agnostic render-graph node (DESIGN §3), modelled on Falcor's reflect/compile/execute:
//   - construction adopts the host's Vulkan objects (handles + vkGetInstanceProcAddr) and loads its own
//     function tables; requirements() lists what the host must enable first;
//   - reflect() is cheap and pure: the resources it reads/writes and the state it expects them in;
//   - compile() builds the passes for the host's target formats and depth convention;
//   - execute() plans, then records into the host's command buffer: per camera, the focus pass and the
//     filter pass per proxy instance over the proxy's screen rectangle, then one composite render pass that
//     draws every instance into the host's colour and depth targets with the ordinary depth test.
//     Everything that can fail (input, views read from the sources, images, sets) is done while planning,
//     so an execute that throws has recorded nothing. Its own per-frame objects are destroyed once the
//     host's completed frame passes them.
// The passes live beside their shaders (FocusPass/, FilterPass/, CompositePass/); the node orchestrates them
// (docs/node.md, "Inside the node"). No global state: any number of nodes, assets and instances may coexist.
#include "Gpu/Context.hpp"
#include "Node/DeferredDestruction.hpp"
#include "Node/NodeAsset.hpp"
#include "Node/NodeTypes.hpp"

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace lf::node {

class FocusPass;
class FilterPass;
class CompositePass;
class FrameArenas;
struct FrameArena;
struct ArenaSize;
struct InstanceState;
struct DrawItem;
namespace shader {
struct PriorRays;
struct HistoryParams;
} // namespace shader

class LightFieldNode {
public:
    static NodeRequirements requirements();

    // The host's objects must outlive the node; the queue family must support graphics and compute.
    explicit LightFieldNode(const gpu::HostVulkan& host, gpu::LogCallback log = {},
                            NodeSettings settings = {});
    // The host must have finished every frame the node recorded (e.g. vkDeviceWaitIdle) before destroying it.
    ~LightFieldNode();
    LightFieldNode(const LightFieldNode&) = delete;
    LightFieldNode& operator=(const LightFieldNode&) = delete;

    gpu::Context& context() { return *context_; }
    const NodeSettings& settings() const { return settings_; }
    void setSettings(const NodeSettings& settings); // validated; takes effect at the next execute

    std::vector<ResourceDecl> reflect() const;
    void compile(const CompileDesc& desc);
    bool compiled() const { return composite_ != nullptr; }

    // Uploads an asset on the node's device (a hostless submission: not while the host records a frame that
    // it has not submitted yet on the same queue from another thread). With the node's
    // viewDisparityTolerance 0 the asset leaves the views' own disparity with the source (AssetOptions).
    std::shared_ptr<NodeAsset> createAsset(std::shared_ptr<AssetSource> source,
                                           const AssetOptions& options = {});
    // The same for a source the caller keeps alive (for as long as the asset when it streams its views).
    std::shared_ptr<NodeAsset> createAsset(AssetSource& source, const AssetOptions& options = {});

    InstanceId createInstance(const InstanceDesc& desc);
    void updateInstance(InstanceId id, const InstanceDesc& desc);
    const InstanceDesc& instanceDesc(InstanceId id) const;
    // Its focus maps are destroyed once `frame` has completed.
    void destroyInstance(InstanceId id, std::uint64_t frame);
    std::size_t instanceCount() const { return instances_.size(); }
    InstanceMemory instanceMemory(InstanceId id) const;
    // Objects waiting for the host's completed frame to pass the frame that last used them.
    std::size_t pendingDestructions() const { return retired_.pending(); }
    const FrameViewStats& lastFrameViews() const { return frameViews_; }
    // The GPU time of `frame`'s passes (NodeSettings::passTimestamps), once the host has completed it and
    // until the node recycles that frame's objects (the next execute after it completes); nullopt when
    // the frame was recorded without timestamps or the queue has none.
    std::optional<PassTimes> passTimes(std::uint64_t frame) const;

    // Draws every instance for each camera of `context` (1 to kMaxCameras). The targets must be in the states
    // reflect() declares; they are left in them. Throws lf::Error, having recorded nothing, when the input
    // is bad or a view cannot be read.
    void execute(const ExecuteContext& context);

private:
    void validateInstance(const InstanceDesc& desc) const;
    InstanceState& instance(InstanceId id);
    const InstanceState& instance(InstanceId id) const;
    // Plan: every instance for every camera, with all resources, views and sets it needs (may throw).
    std::vector<std::vector<DrawItem>> plan(const ExecuteContext& context, FrameArena& arena);
    void resolve(DrawItem& item, FrameArena& arena, std::uint64_t frame, bool cameraCut);
    // The temporal prior of the item's instance for this frame (dropped by a cut), as its focus pass reads
    // it.
    shader::PriorRays resolvePrior(DrawItem& item, bool cameraCut);
    // The colour history's block for this frame (its images made; dropped by a cut or a frame not drawn).
    shader::HistoryParams resolveColourHistory(DrawItem& item, std::uint64_t frame, bool cameraCut);
    // Record: commands only.
    void record(const ExecuteContext& context, FrameArena& arena, std::vector<std::vector<DrawItem>>& items);
    ArenaSize arenaSize(std::size_t cameras) const;
    // Replaces the focus pass (settings change) and, with it, every frame arena (they hold its sets).
    void adoptFocusPass(std::unique_ptr<FocusPass> pass);

    std::unique_ptr<gpu::Context> context_;
    NodeSettings settings_;
    std::unique_ptr<FocusPass> focus_; // built at compile, rebuilt when the focus settings change
    std::unique_ptr<FilterPass> filter_;
    std::unique_ptr<CompositePass> composite_; // built at compile
    std::map<InstanceId, std::unique_ptr<InstanceState>> instances_;
    InstanceId nextInstance_ = 1;
    DeferredDestruction retired_;
    std::unique_ptr<FrameArenas> arenas_;
    std::uint64_t lastFrame_ = 0; // the latest frame execute recorded
    FrameViewStats frameViews_;
};

} // namespace lf::node
