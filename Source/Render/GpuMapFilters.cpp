#include "Render/GpuMapFilters.hpp"

#include "Core/Error.hpp"
#include "Gpu/Descriptors.hpp"
#include "Render/GpuPasses.hpp"
#include "lf_shared.h"

namespace lf {

namespace {

// Source and destination maps; the weighted median also reads the guide colours (binding 2).
gpu::ComputePipeline makeFilter(const gpu::Context& context, const char* shader, bool guided = false) {
    std::vector<gpu::BindingDesc> bindings{{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                           {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
    if (guided) {
        bindings.push_back({2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});
    }
    return makeShaderPipeline(context, shader, bindings, sizeof(shader::MapFilterPush));
}

} // namespace

GpuMapFilters::GpuMapFilters(const gpu::Context& context)
    : median_(makeFilter(context, "median3x3")), kuwahara_(makeFilter(context, "kuwahara")),
      snn_(makeFilter(context, "snn")), weightedMedian_(makeFilter(context, "weighted_median", true)) {}

const gpu::ComputePipeline& GpuMapFilters::pipeline(MapFilter filter) const {
    switch (filter) {
    case MapFilter::Median:
        return median_;
    case MapFilter::Kuwahara:
        return kuwahara_;
    case MapFilter::SymmetricNearestNeighbour:
        return snn_;
    case MapFilter::WeightedMedian:
        return weightedMedian_;
    }
    return median_;
}

int GpuMapFilters::record(VkCommandBuffer cmd, std::span<const MapFilter> filters,
                          std::span<gpu::Image, 2> maps, int current, int width, int height,
                          gpu::DescriptorArena& sets, const MapFilterGuide& guide) const {
    const shader::MapFilterPush push{{width, height}, guide.sigma, 0.0f};
    for (const MapFilter filter : filters) {
        gpu::Image& source = maps[current];
        gpu::Image& destination = maps[1 - current];
        source.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_READ_BIT);
        destination.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_WRITE_BIT);
        const gpu::ComputePipeline& filterPipeline = pipeline(filter);
        VkDescriptorSet set = VK_NULL_HANDLE;
        if (filter == MapFilter::WeightedMedian) {
            if (!guide.colours) {
                fail(Errc::Internal, "the weighted median filter needs the scan's guide colours");
            }
            guide.colours->transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_READ_BIT);
            const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::storageImage(0, source),
                                                   gpu::DescriptorWrite::storageImage(1, destination),
                                                   gpu::DescriptorWrite::storageImage(2, *guide.colours)};
            set = filterPipeline.allocateSet(sets, writes);
        } else {
            const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::storageImage(0, source),
                                                   gpu::DescriptorWrite::storageImage(1, destination)};
            set = filterPipeline.allocateSet(sets, writes);
        }
        dispatchPerTexel(filterPipeline, cmd, set, push, width, height);
        current = 1 - current;
    }
    return current;
}

} // namespace lf
