#pragma once
// The GPU side of one light field asset, shared by every proxy instance that shows it: the views in one 2D
// array image, the per-cell focus maps (precomputed mode) in another, each view's own disparity (where the
// source has it) in a third, the grid and the focus range.
#include "Core/Grid.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Node/AssetSource.hpp"
#include "Node/ViewResidency.hpp"
#include "Render/FocusSettings.hpp"

#include <memory>
#include <optional>
#include <span>
#include <string>

namespace lf::node {

struct AssetOptions {
    // Compute per-cell focus maps in memory (one render per cell) when the source stores none, so the
    // precomputed and hybrid focus modes can be used.
    bool computeCellMaps = false;
    // For those maps; mapDivisor sets their size. The renderer's defaults, but 32 hypotheses, as the node's
    // live scan keeps (NodeSettings::focus; issue 13 made the renderer's 16): the precomputed mode reproduces
    // a 32-hypothesis render (NodeConsistencyTests, >= 50 dB) only with them (48.4 dB with 16).
    FocusSettings cellMapSettings = [] {
        FocusSettings f;
        f.hypotheses = 32;
        return f;
    }();
    std::optional<FocusRange> range; // overrides the source's range (else automatic when it has none)
    // GPU slots for views: 0 = every view, uploaded at creation. Fewer: views are streamed in as the
    // frames' rays need them (the source is kept and read on demand; the array grows if a frame needs more).
    int residentViews = 0;
    // View level of detail (issue 12): make the views' mip chain on the GPU at upload (ViewLevels: levels
    // down to 1/16, streamed views included) and sample, per ray, the level whose texels match the target
    // pixel, in the focus scan and the composite. Off: level 0 only, as before (and 1/3 less view memory).
    bool levelOfDetail = false;
    // Upload each view's own disparity where the source has it (the composite's per-ray focus, docs/node.md
    // "Per-view disparity"). LightFieldNode::createAsset clears it for a node whose viewDisparityTolerance
    // is 0, which never reads it: the asset then neither holds it (12.25 MiB R32F, 6.13 MiB R16F for the
    // bundled box) nor asks the source for it (an .lfa source decodes it at the first ask).
    bool viewDisparity = true;
};

// Device memory of one asset, bytes.
struct AssetMemory {
    std::uint64_t views = 0;         // the GPU view array: every view, or the streaming slots
    std::uint64_t coarseViews = 0;   // their pyramid levels (the live scan's coarse pass), RGBA16F
    std::uint64_t viewLevels = 0;    // the views' mip levels beyond level 0 (AssetOptions::levelOfDetail)
    std::uint64_t cellMaps = 0;      // per-cell focus maps (a 1-texel placeholder when there are none)
    std::uint64_t viewDisparity = 0; // each view's own disparity, R16F (a 1-texel placeholder when none)
    int viewsResident = 0;
    int viewCount = 0;
    std::uint64_t total() const { return views + coarseViews + viewLevels + cellMaps + viewDisparity; }
};

class NodeAsset {
public:
    // Reads the views from `source` and uploads them through `context` (a hostless submission on the
    // context's queue: create assets outside the host's frame recording); a streaming asset keeps the source
    // and reads views on demand. Throws lf::Error naming the source.
    NodeAsset(gpu::Context& context, std::shared_ptr<AssetSource> source, const AssetOptions& options = {});

    const GridMetadata& grid() const { return grid_; }
    const FocusRange& range() const { return range_; }
    const std::string& name() const { return name_; }
    bool hasCellMaps() const { return hasCellMaps_; }
    int cellMapWidth() const { return int(cellMaps_.width()); }
    int cellMapHeight() const { return int(cellMaps_.height()); }
    const gpu::Image& views() const { return residency_.image(); }
    const gpu::Image& coarseViews() const { return residency_.coarse(); }
    // The levels of views() the shaders may sample (its mip levels; 1: level 0 only).
    int viewLevelCount() const { return residency_.levelCount(); }
    bool streaming() const { return residency_.streaming(); }
    ResidencyStats residency() const { return residency_.stats(); }
    // Per frame (LightFieldNode::execute): the views this frame's rays need, read from the source and
    // staged while the node plans (stage, which may throw; abandonStaged if the frame is then not recorded),
    // uploaded when it records (recordStaged); and the views expected next, passed to the source to decode
    // ahead (prefetch).
    void beginFrame(std::uint64_t frame, std::uint64_t completedFrame) {
        residency_.beginFrame(frame, completedFrame);
    }
    void stage(std::span<const int> views);
    void recordStaged(VkCommandBuffer cmd) { residency_.recordStaged(cmd); }
    void abandonStaged() { residency_.abandonStaged(); }
    void prefetch(std::span<const int> views);
    std::span<const std::int32_t> slotTable() const { return residency_.slotTable(); }
    const gpu::Image& cellMaps() const { return cellMaps_; }
    // Each grid view's own disparity (AssetSource::viewDisparityMaps), one layer per view (index r·S + c, all
    // resident, not streamed), R16F at the maps' size (ViewDisparityTexture.hpp); a 1-texel placeholder when
    // the source has none or AssetOptions::viewDisparity was off.
    bool hasViewDisparity() const { return hasViewDisparity_; }
    const gpu::Image& viewDisparity() const { return viewDisparity_; }
    int viewDisparityDivisor() const { return viewDisparityDivisor_; }
    AssetMemory memory() const;

private:
    std::string name_;
    GridMetadata grid_;
    FocusRange range_;
    std::shared_ptr<AssetSource> source_; // kept only while streaming
    ViewResidency residency_;
    gpu::Image cellMaps_;
    bool hasCellMaps_ = false;
    gpu::Image viewDisparity_;
    bool hasViewDisparity_ = false;
    int viewDisparityDivisor_ = 1;
};

} // namespace lf::node
