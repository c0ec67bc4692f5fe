#include "Render/GpuMapFilters.hpp"

#include "Gpu/Descriptors.hpp"
#include "Render/GpuPasses.hpp"
#include "lf_shared.h"

namespace lf {

namespace {

gpu::ComputePipeline makeFilter(const gpu::Context& context, const char* shader) {
    return makeShaderPipeline(context, shader,
                              {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                              sizeof(shader::MapFilterPush));
}

} // namespace

GpuMapFilters::GpuMapFilters(const gpu::Context& context)
    : median_(makeFilter(context, "median3x3")), kuwahara_(makeFilter(context, "kuwahara")),
      snn_(makeFilter(context, "snn")) {}

const gpu::ComputePipeline& GpuMapFilters::pipeline(MapFilter filter) const {
    switch (filter) {
    case MapFilter::Median:
        return median_;
    case MapFilter::Kuwahara:
        return kuwahara_;
    case MapFilter::SymmetricNearestNeighbour:
        return snn_;
    }
    return median_;
}

int GpuMapFilters::record(VkCommandBuffer cmd, std::span<const MapFilter> filters,
                          std::span<gpu::Image, 2> maps, int current, int width, int height,
                          gpu::DescriptorArena& sets) const {
    const shader::MapFilterPush push{{width, height}};
    for (const MapFilter filter : filters) {
        gpu::Image& source = maps[current];
        gpu::Image& destination = maps[1 - current];
        source.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_READ_BIT);
        destination.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_WRITE_BIT);
        const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::storageImage(0, source),
                                               gpu::DescriptorWrite::storageImage(1, destination)};
        const gpu::ComputePipeline& filterPipeline = pipeline(filter);
        const VkDescriptorSet set = filterPipeline.allocateSet(sets, writes);
        dispatchPerTexel(filterPipeline, cmd, set, push, width, height);
        current = 1 - current;
    }
    return current;
}

} // namespace lf
