#include "Render/GpuMapFilters.hpp"

#include "Core/Error.hpp"
#include "Gpu/Descriptors.hpp"
#include "Render/GpuPasses.hpp"
#include "lf_shared.h"

namespace lf {

namespace {

gpu::ComputePipeline makeFilter(const gpu::Context& context, const char* shader) {
    return makeShaderPipeline(context, shader, GpuMapFilters::bindings(), sizeof(shader::MapFilterPush));
}

} // namespace

const std::vector<gpu::BindingDesc>& GpuMapFilters::bindings() {
    static const std::vector<gpu::BindingDesc> kBindings{{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                                         {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                                         {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
    return kBindings;
}

GpuMapFilters::GpuMapFilters(const gpu::Context& context)
    : median_(makeFilter(context, "median3x3")), kuwahara_(makeFilter(context, "kuwahara")),
      snn_(makeFilter(context, "snn")), weightedMedian_(makeFilter(context, "weighted_median")) {}

void GpuMapFilters::resetSets() {
    median_.resetSets();
    kuwahara_.resetSets();
    snn_.resetSets();
    weightedMedian_.resetSets();
}

gpu::ComputePipeline& GpuMapFilters::pipeline(MapFilter filter) {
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
                          std::span<gpu::Image, 2> maps, int current, const MapFilterGuide& guide) {
    return recordWith(
        cmd, filters, maps, current, int(maps[0].width()), int(maps[0].height()),
        [](gpu::ComputePipeline& p) { return p.allocateSet(); }, guide);
}

int GpuMapFilters::record(VkCommandBuffer cmd, std::span<const MapFilter> filters,
                          std::span<gpu::Image, 2> maps, int current, int width, int height,
                          gpu::DescriptorAllocator& sets, const MapFilterGuide& guide) {
    return recordWith(
        cmd, filters, maps, current, width, height, [&](gpu::ComputePipeline&) { return sets.allocate(); },
        guide);
}

int GpuMapFilters::recordWith(VkCommandBuffer cmd, std::span<const MapFilter> filters,
                              std::span<gpu::Image, 2> maps, int current, int width, int height,
                              const SetSource& allocate, const MapFilterGuide& guide) {
    const shader::MapFilterPush push{{width, height}, guide.sigma, 0.0f};
    for (const MapFilter filter : filters) {
        gpu::Image& source = maps[current];
        gpu::Image& destination = maps[1 - current];
        source.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_READ_BIT);
        destination.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_WRITE_BIT);
        gpu::ComputePipeline& filterPipeline = pipeline(filter);
        const VkDescriptorSet set = allocate(filterPipeline);
        if (filter == MapFilter::WeightedMedian) {
            if (!guide.colours) {
                fail("the weighted median filter needs the scan's guide colours");
            }
            guide.colours->transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_READ_BIT);
            const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::storageImage(0, source),
                                                   gpu::DescriptorWrite::storageImage(1, destination),
                                                   gpu::DescriptorWrite::storageImage(2, *guide.colours)};
            filterPipeline.writeSet(set, writes);
        } else {
            const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::storageImage(0, source),
                                                   gpu::DescriptorWrite::storageImage(1, destination)};
            filterPipeline.writeSet(set, writes);
        }
        dispatchPerTexel(filterPipeline, cmd, set, push, width, height);
        current = 1 - current;
    }
    return current;
}

} // namespace lf
