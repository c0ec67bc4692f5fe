#pragma once
// The node's focus pass (node_focus.comp beside this file): one compute dispatch per proxy instance and
// camera (two for the pyramid scan) that writes the instance's screen-space focus map over its screen
// rectangle: the live scan along each host ray, the precomputed per-cell maps reprojected, or both
// (hybrid). Its inputs are the instance's ProxyRays block (node_shared.h)
// and its FocusParams block (focus_params.h), all in the frame arena's buffer.
//
// Life cycle: made for one FocusSettings (the node rebuilds it when they change); per frame the node calls
// writeSets() while it plans (allocations, may throw) and record() while it records (commands only).
#include "Gpu/Buffer.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"
#include "Node/NodeTypes.hpp"
#include "focus_params.h"

#include <array>
#include <functional>
#include <map>
#include <vector>

namespace lf::node {

// What a focus dispatch scans (the pass timestamps tell them apart).
enum class FocusDispatch { Scan, PyramidCoarse, AroundPrior, PriorFallback };

class NodeAsset;

// The focus maps of one instance seen by one camera: the pass writes maps[0] (and `coarse`, the pyramid's
// half-resolution map), the filter pass ping-pongs between maps[0] and maps[1].
struct FocusMaps {
    gpu::Image maps[2];
    gpu::Image coarse;
    gpu::Image guide; // the scan's consensus colours (RGBA16F), where the filter chain has a weighted median
    gpu::Buffer priorList; // the temporal prior's fallback list (temporal_prior.h), where the prior is on
    gpu::Image raw; // and the scan's map before the filter chain (a still camera's next prior), live only
    gpu::Image age; // and the frames each texel's value went unscanned (scan turns), live only
    bool fits(int width, int height, bool pyramid, bool guided, bool listed) const;
    std::uint64_t bytes() const;
};

// Where one item's blocks lie in the frame's uniform buffer.
struct ItemBuffers {
    const gpu::Buffer* buffer = nullptr;
    VkDeviceSize raysOffset = 0;  // shader::ProxyRays
    VkDeviceSize tableOffset = 0; // the asset's view -> slot table (int32 per view)
    VkDeviceSize tableBytes = 0;
    VkDeviceSize priorOffset = 0;           // shader::PriorRays (temporal_prior.h)
    VkDeviceSize focusParamsOffset = 0;     // shader::FocusParams (focus_params.h)
    VkDeviceSize compositeParamsOffset = 0; // shader::CompositeParams (composite_params.h)
    VkDeviceSize historyOffset = 0;         // shader::HistoryParams (colour_history.h)
};

// One instance seen by one camera, as the focus pass sees it.
struct FocusItem {
    const NodeAsset* asset = nullptr;
    FocusMaps* maps = nullptr;
    int mapWidth = 0; // texels over the rectangle
    int mapHeight = 0;
    FocusMode mode = FocusMode::Live;
    shader::FocusParams params{};
    // The temporal prior: a narrow scan around the previous frame's focus (its result map), reprojected, then
    // (live) the full scan of the texels where it is missing or no longer fits.
    bool prior = false;
    const gpu::Image* previousMap = nullptr;
    // Its age map and unfiltered map, where the previous frame wrote them (a live scan around its prior).
    const gpu::Image* previousAges = nullptr;
    const gpu::Image* previousRaw = nullptr;
    bool levels = false; // the asset has the views' level-of-detail chain
    ItemBuffers buffers;
    std::array<VkDescriptorSet, 2> sets{}; // per dispatch, from writeSets
};

class FocusPass {
public:
    // Dispatches (and so descriptor sets) per item at most: the pyramid's coarse and refinement passes.
    static constexpr std::uint32_t kSetsPerItem = 2;

    FocusPass(const gpu::Context& context, const FocusSettings& focus);

    static const std::vector<gpu::BindingDesc>& bindings();
    const FocusSettings& settings() const { return settings_; }

    // The FocusParams block of an instance: the node's settings, its focus mode and the asset's cell maps;
    // `blockRadius` in target px, `mapScale` target px per map texel.
    shader::FocusParams params(const NodeSettings& settings, FocusMode mode, float blockRadius,
                               float mapScale, const NodeAsset& asset) const;
    // Whether the item's map is scanned live (and so filtered by the filter pass).
    bool scansLive(FocusMode mode) const;
    // Whether an instance in `mode` can scan around a temporal prior (live per-pixel and hybrid).
    bool scansAroundPrior(FocusMode mode) const;
    // Builds the pipelines the item's dispatches need that are made on first use (the temporal prior's, those
    // of assets with the level-of-detail chain; plan time).
    void preparePipelines(const FocusItem& item);
    // Focus maps for a map of up to width x height texels, with the prior's fallback list where `prior`
    // (replacing `maps` when too small; the old images go to `retired`, which the caller keeps until the
    // frames that used them complete).
    void ensureMaps(FocusMaps& maps, int width, int height, bool prior,
                    std::vector<FocusMaps>& retired) const;

    // Allocates the item's descriptor sets from `sets` (the frame's arena) and writes them (plan time: may
    // throw).
    void writeSets(FocusItem& item, gpu::DescriptorArena& sets) const;
    // Records the item's dispatches, which write maps[0] (record time: commands only, every input resolved
    // by writeSets).
    // `dispatched` (when given) is called after each dispatch with its kind, for the pass timestamps.
    void record(VkCommandBuffer cmd, FocusItem& item,
                const std::function<void(FocusDispatch)>& dispatched = {}) const;

private:
    const gpu::ComputePipeline& pipeline(int key) const;
    // The temporal prior's fallback list: emptied before the narrow dispatch, handed to the fallback's after.
    void startPriorList(VkCommandBuffer cmd, const gpu::Buffer& list) const;
    void finishPriorList(VkCommandBuffer cmd, const gpu::Buffer& list) const;
    static int pipelineKey(int scan, bool levels);
    // The unfiltered map and the age map the item writes, or the placeholder.
    gpu::Image& rawTarget(const FocusItem& item) const;
    gpu::Image& ageTarget(const FocusItem& item) const;
    // The previous frame's age and unfiltered maps the item reads, or the placeholder (the shader then reads
    // neither).
    gpu::Image& previousAges(const FocusItem& item) const;
    gpu::Image& previousRaw(const FocusItem& item) const;
    std::vector<int> dispatchScans(const FocusItem& item) const; // LF_SCAN_* (or kPriorScan) per dispatch
    gpu::ComputePipeline makePipeline(int scan, int priorKey, bool levels) const; // priorKey 0: none

    const gpu::Context* context_;
    FocusSettings settings_;
    gpu::Sampler linear_;
    gpu::Sampler nearest_;
    // Bound as the guide where the chain has no weighted median (the binding is declared RGBA16F). Its layout
    // changes in record(), which is const towards the pass' settings.
    mutable gpu::Image placeholderGuide_;
    mutable gpu::Image placeholderRaw_; // bound as the unfiltered and age maps where none is written (R32F)
    std::map<int, gpu::ComputePipeline> pipelines_; // by LF_SCAN_*, and the prior's keys
    gpu::Image noPrevious_;                         // bound as the previous maps where there are none
    gpu::Buffer noList_;                            // bound as the fallback list where there is none
};

} // namespace lf::node
