#include "Render/GpuDepthOfField.hpp"

#include "Gpu/Descriptors.hpp"
#include "Render/GpuPasses.hpp"
#include "lf_shared.h"

namespace lf {

GpuDepthOfField::GpuDepthOfField(const gpu::Context& context)
    : context_(context), blur_(makeShaderPipeline(context, "depth_of_field",
                                                  {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                                   {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                                                   {2, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                                                  sizeof(shader::DepthOfFieldPush))) {}

gpu::Image& GpuDepthOfField::scratch(const gpu::Image& colour) {
    if (!scratch_.valid() || scratch_.width() != colour.width() || scratch_.height() != colour.height()) {
        gpu::ImageDesc desc;
        desc.width = colour.width();
        desc.height = colour.height();
        desc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
        desc.usage = VK_IMAGE_USAGE_STORAGE_BIT;
        desc.name = "lf::GpuDepthOfField horizontal pass";
        scratch_ = gpu::Image(context_, desc);
    }
    return scratch_;
}

void GpuDepthOfField::record(VkCommandBuffer cmd, const DefocusKernel& kernel, gpu::Image& map,
                             gpu::Image& colour, gpu::DescriptorArena& sets) {
    gpu::Image& middle = scratch(colour);
    const int width = int(colour.width());
    const int height = int(colour.height());
    shader::DepthOfFieldPush push{};
    push.outputSize = {width, height};
    push.mapSize = {int(map.width()), int(map.height())};
    push.focus = kernel.focus;
    push.range = kernel.range;
    push.tapsPerDefocus = kernel.tapsPerDefocus;
    push.maxTaps = kernel.maxTaps;
    map.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_READ_BIT);
    gpu::Image* passes[2][2] = {{&colour, &middle}, {&middle, &colour}};
    for (int axis = 0; axis < 2; ++axis) {
        gpu::Image& source = *passes[axis][0];
        gpu::Image& destination = *passes[axis][1];
        source.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_READ_BIT);
        destination.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kComputeStage, VK_ACCESS_SHADER_WRITE_BIT);
        const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::storageImage(0, map),
                                               gpu::DescriptorWrite::storageImage(1, source),
                                               gpu::DescriptorWrite::storageImage(2, destination)};
        push.axis = axis == 0 ? shader::ivec2(1, 0) : shader::ivec2(0, 1);
        dispatchPerTexel(blur_, cmd, blur_.allocateSet(sets, writes), push, width, height);
    }
}

} // namespace lf
