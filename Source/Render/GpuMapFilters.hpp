#pragma once
// The focus-map filter chain on the GPU (median3x3.comp, kuwahara.comp, snn.comp, weighted_median.comp):
// each filter reads one of two same-size maps and writes the other; the weighted median also reads the
// scan's guide colours (RGBA16F, binding 2). The CPU reference is Render/MapFilters.hpp. Used by the
// renderer and the node's filter pass alike.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/Image.hpp"
#include "Render/FocusSettings.hpp"

#include <span>
#include <vector>

namespace lf {

// The guided filters' guide: the scan's consensus colours at the map's size, and FocusSettings::guideSigma.
struct MapFilterGuide {
    gpu::Image* colours = nullptr;
    float sigma = 0.05f;
};

class GpuMapFilters {
public:
    explicit GpuMapFilters(const gpu::Context& context);

    // Records `filters` in order over the top-left width x height texels of the maps, ping-ponging between
    // maps[0] and maps[1] starting from maps[current], one set per filter from `sets`; returns the index of
    // the map holding the result. At most kMaxMapFilters filters. `guide` (in GENERAL layout) is needed
    // when the chain has a weighted median (throws lf::Error without).
    int record(VkCommandBuffer cmd, std::span<const MapFilter> filters, std::span<gpu::Image, 2> maps,
               int current, int width, int height, gpu::DescriptorArena& sets,
               const MapFilterGuide& guide = {}) const;

private:
    const gpu::ComputePipeline& pipeline(MapFilter filter) const;
    gpu::ComputePipeline median_;
    gpu::ComputePipeline kuwahara_;
    gpu::ComputePipeline snn_;
    gpu::ComputePipeline weightedMedian_;
};

} // namespace lf
