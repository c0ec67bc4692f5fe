#pragma once
// The focus-map filter chain on the GPU (median3x3.comp, kuwahara.comp, snn.comp): each filter reads
// one of two same-size maps and writes the other. The CPU reference is Render/MapFilters.hpp.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Render/FocusSettings.hpp"

#include <span>

namespace lf {

class GpuMapFilters {
public:
    explicit GpuMapFilters(const gpu::Context& context);

    // Forgets the descriptor sets of the previous submission (call before recording a new one).
    void resetSets();
    // Records `filters` in order, ping-ponging between maps[0] and maps[1] starting from maps[current];
    // returns the index of the map holding the result. At most kMaxMapFilters filters.
    int record(VkCommandBuffer cmd, std::span<const MapFilter> filters, std::span<gpu::Image, 2> maps,
               int current);

private:
    gpu::ComputePipeline& pipeline(MapFilter filter);
    gpu::ComputePipeline median_;
    gpu::ComputePipeline kuwahara_;
    gpu::ComputePipeline snn_;
};

} // namespace lf
