#pragma once
// The engine-agnostic render-graph node (DESIGN §3), modelled on Falcor's reflect/compile/execute:
//   - construction adopts the host's Vulkan objects (handles + vkGetInstanceProcAddr) and loads its own
//     function tables; requirements() lists what the host must enable first;
//   - reflect() is cheap and pure: the resources it reads/writes and the state it expects them in;
//   - compile() builds the pipelines for the host's target formats and depth convention;
//   - execute() only records into the host's command buffer: per camera, a compute focus pass per proxy
//     instance (live scan, precomputed reprojection or hybrid) over the proxy's screen rectangle, then one
//     render pass that composites every instance into the host's colour and depth targets with the ordinary
//     depth test. Its own per-frame objects are destroyed once the host's completed frame passes them.
// No global state: any number of nodes, assets and instances may coexist.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/GraphicsPipeline.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/RenderPass.hpp"
#include "Gpu/Sampler.hpp"
#include "Node/DeferredDestruction.hpp"
#include "Node/NodeAsset.hpp"
#include "Node/NodeTypes.hpp"
#include "Render/GpuMapFilters.hpp"

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace lf::node {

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
    bool compiled() const { return composite_.valid(); }

    // Uploads an asset on the node's device (a hostless submission: not while the host records a frame that
    // it has not submitted yet on the same queue from another thread).
    std::shared_ptr<NodeAsset> createAsset(std::shared_ptr<AssetSource> source,
                                           const AssetOptions& options = {});
    // The same for a source the caller keeps alive (for as long as the asset when it streams its views).
    std::shared_ptr<NodeAsset> createAsset(AssetSource& source, const AssetOptions& options = {});

    InstanceId createInstance(const InstanceDesc& desc);
    void updateInstance(InstanceId id, const InstanceDesc& desc);
    const InstanceDesc& instanceDesc(InstanceId id) const { return instance(id).desc; }
    // Its focus maps are destroyed once `frame` has completed.
    void destroyInstance(InstanceId id, std::uint64_t frame);
    std::size_t instanceCount() const { return instances_.size(); }
    InstanceMemory instanceMemory(InstanceId id) const;
    // Objects waiting for the host's completed frame to pass the frame that last used them.
    std::size_t pendingDestructions() const { return retired_.pending(); }
    const FrameViewStats& lastFrameViews() const { return frameViews_; }

    // Draws every instance for each camera of `context` (1 or 2). The targets must be in the states
    // reflect() declares; they are left in them.
    void execute(const ExecuteContext& context);

private:
    struct FocusMaps {
        gpu::Image maps[2]; // scan + filter ping-pong
        gpu::Image coarse;  // the pyramid scan's half-resolution map
    };
    struct Instance {
        InstanceDesc desc;
        std::vector<FocusMaps> perView;                          // one pair per camera index
        std::vector<std::optional<glm::mat4>> previousModelView; // per camera: last frame's, for prefetching
    };
    struct FrameArena;
    struct Prepared;

    void validateInstance(const InstanceDesc& desc) const;
    // The focus pass' pipelines for `focus` (keyed by LF_SCAN_*: brute force, which precomputed and hybrid
    // modes use too, and the live scan's passes), replacing the previous ones once frames in flight end.
    void buildFocusPipelines(const FocusSettings& focus);
    gpu::ComputePipeline& focusPipeline(int scan);
    Instance& instance(InstanceId id);
    const Instance& instance(InstanceId id) const;
    FocusMaps& mapsFor(Instance& instance, std::size_t view, int width, int height, std::uint64_t frame);
    std::optional<Prepared> prepare(const ExecuteContext& context, Instance& instance, std::size_t viewIndex);
    void requireViews(const ExecuteContext& context, Instance& instance, std::size_t viewIndex,
                      Prepared& prepared);
    void recordFocus(VkCommandBuffer cmd, FrameArena& arena, Prepared& prepared);
    void recordComposite(VkCommandBuffer cmd, FrameArena& arena, const ViewTarget& view,
                         std::span<Prepared> prepared);
    // A frame's arena with room for `slots` items and slot tables of `maxViews` views: a recycled one whose
    // frame has completed, or a new one. Steady frames allocate no device memory.
    std::unique_ptr<FrameArena> takeArena(std::size_t slots, int maxViews, std::uint64_t completedFrame);

    std::unique_ptr<gpu::Context> context_;
    NodeSettings settings_;
    CompileDesc compiled_;
    gpu::Sampler linear_;
    gpu::Sampler nearest_;
    std::map<int, gpu::ComputePipeline> focus_; // by LF_SCAN_*
    std::unique_ptr<GpuMapFilters> filters_;    // the renderer's filter chain, with the frames' own sets
    bool pipelinesBuilt_ = false;
    gpu::RenderPass renderPass_;
    gpu::GraphicsPipeline composite_;
    std::map<InstanceId, Instance> instances_;
    InstanceId nextInstance_ = 1;
    DeferredDestruction retired_;
    std::deque<std::pair<std::uint64_t, std::unique_ptr<FrameArena>>> arenasInFlight_; // by frame
    std::vector<std::unique_ptr<FrameArena>> freeArenas_;
    std::uint64_t lastFrame_ = 0; // the latest frame execute recorded
    FrameViewStats frameViews_;
};

} // namespace lf::node
