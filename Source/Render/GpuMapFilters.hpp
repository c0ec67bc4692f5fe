#pragma once
// The focus-map filter chain on the GPU (median3x3.comp, kuwahara.comp, snn.comp): each filter reads
// one of two same-size maps and writes the other. The CPU reference is Render/MapFilters.hpp. Used by the
// renderer and the node's filter pass alike.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/Image.hpp"
#include "Render/FocusSettings.hpp"

#include <span>
#include <vector>

namespace lf {

class GpuMapFilters {
public:
    explicit GpuMapFilters(const gpu::Context& context);

    // Records `filters` in order over the top-left width x height texels of the maps, ping-ponging between
    // maps[0] and maps[1] starting from maps[current], one set per filter from `sets`; returns the index of
    // the map holding the result. At most kMaxMapFilters filters.
    int record(VkCommandBuffer cmd, std::span<const MapFilter> filters, std::span<gpu::Image, 2> maps,
               int current, int width, int height, gpu::DescriptorArena& sets) const;

private:
    const gpu::ComputePipeline& pipeline(MapFilter filter) const;
    gpu::ComputePipeline median_;
    gpu::ComputePipeline kuwahara_;
    gpu::ComputePipeline snn_;
};

} // namespace lf
