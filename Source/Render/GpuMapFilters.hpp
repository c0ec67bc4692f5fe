#pragma once
// The focus-map filter chain on the GPU (median3x3.comp, kuwahara.comp, snn.comp, weighted_median.comp):
// each filter reads one of two same-size maps and writes the other; the weighted median also reads the
// scan's guide colours (RGBA16F, binding 2). The CPU reference is Render/MapFilters.hpp.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Render/FocusSettings.hpp"

#include <functional>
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

    // Forgets the descriptor sets of the previous submission (call before recording a new one).
    void resetSets();
    // Records `filters` in order, ping-ponging between maps[0] and maps[1] starting from maps[current];
    // returns the index of the map holding the result. At most kMaxMapFilters filters.
    // `guide` (in GENERAL layout) is needed when the chain has a weighted median (throws lf::Error without).
    int record(VkCommandBuffer cmd, std::span<const MapFilter> filters, std::span<gpu::Image, 2> maps,
               int current, const MapFilterGuide& guide = {});
    // The same over the top-left width x height texels of the maps, with the sets taken from `sets` (a pool
    // of bindings(): every filter's layout is defined the same), e.g. one per frame in flight.
    int record(VkCommandBuffer cmd, std::span<const MapFilter> filters, std::span<gpu::Image, 2> maps,
               int current, int width, int height, gpu::DescriptorAllocator& sets,
               const MapFilterGuide& guide = {});
    VkDescriptorSetLayout setLayout() const { return median_.setLayout(); }
    static const std::vector<gpu::BindingDesc>& bindings();

private:
    using SetSource = std::function<VkDescriptorSet(gpu::ComputePipeline&)>;
    int recordWith(VkCommandBuffer cmd, std::span<const MapFilter> filters, std::span<gpu::Image, 2> maps,
                   int current, int width, int height, const SetSource& allocate, const MapFilterGuide& guide);
    gpu::ComputePipeline& pipeline(MapFilter filter);
    gpu::ComputePipeline median_;
    gpu::ComputePipeline kuwahara_;
    gpu::ComputePipeline snn_;
    gpu::ComputePipeline weightedMedian_;
};

} // namespace lf
