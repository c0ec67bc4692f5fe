#pragma once
// The node's filter pass: the settings' focus-map filter chain (median, Kuwahara, SNN) over one instance's
// live or hybrid focus map, ping-ponging between its two maps. The shaders are the renderer's
// (Shaders/median3x3.comp, kuwahara.comp, snn.comp through Render/GpuMapFilters), so the node's maps are
// filtered exactly as `lightfield render` filters its own; only the map's used area is dispatched.
#include "Gpu/Descriptors.hpp"
#include "Node/FocusPass/FocusPass.hpp"
#include "Render/GpuMapFilters.hpp"

#include <span>
#include <vector>

namespace lf::node {

class FilterPass {
public:
    explicit FilterPass(const gpu::Context& context);

    // Descriptor sets one item takes: one per filter (at least one, so a pool is never empty).
    static std::uint32_t setsPerItem(std::span<const MapFilter> chain);

    // Which of the item's two maps holds its result after `chain` (0 when it is not filtered): known at
    // plan time, so the composite's set can be written before recording.
    static int resultIndex(std::span<const MapFilter> chain, bool filtered);
    // Records the chain over the item's map (setsPerItem sets from `sets`, the frame's arena) when
    // `filtered`.
    void record(VkCommandBuffer cmd, std::span<const MapFilter> chain, float guideSigma, bool filtered,
                FocusItem& item, gpu::DescriptorArena& sets) const;

private:
    GpuMapFilters filters_;
};

} // namespace lf::node
