#include "Render/GpuMapFilters.hpp"

#include "Gpu/Descriptors.hpp"
#include "Render/GpuPasses.hpp"
#include "lf_shared.h"

namespace lf {

namespace {

gpu::ComputePipeline makeFilter(const gpu::Context& context, const char* shader) {
    const VkDescriptorType storageImage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    return makeShaderPipeline(context, shader, {{0, storageImage}, {1, storageImage}},
                              sizeof(shader::MapFilterPush));
}

} // namespace

GpuMapFilters::GpuMapFilters(const gpu::Context& context)
    : median_(makeFilter(context, "median3x3")), kuwahara_(makeFilter(context, "kuwahara")),
      snn_(makeFilter(context, "snn")) {}

void GpuMapFilters::resetSets() {
    median_.resetSets();
    kuwahara_.resetSets();
    snn_.resetSets();
}

gpu::ComputePipeline& GpuMapFilters::pipeline(MapFilter filter) {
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
                          std::span<gpu::Image, 2> maps, int current) {
    const int width = int(maps[0].width());
    const int height = int(maps[0].height());
    const shader::MapFilterPush push{{width, height}};
    for (const MapFilter filter : filters) {
        gpu::Image& source = maps[current];
        gpu::Image& destination = maps[1 - current];
        source.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_READ_BIT);
        destination.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_WRITE_BIT);
        const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::storageImage(0, source),
                                               gpu::DescriptorWrite::storageImage(1, destination)};
        gpu::ComputePipeline& filterPipeline = pipeline(filter);
        dispatchPerTexel(filterPipeline, cmd, filterPipeline.allocateSet(writes), push, width, height);
        current = 1 - current;
    }
    return current;
}

} // namespace lf
