#include "Gpu/ComputePipeline.hpp"

#include "Core/Assert.hpp"
#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/ShaderModule.hpp"

#include <utility>

namespace lf::gpu {

ComputePipeline::ComputePipeline(const Context& context, const ComputePipelineDesc& desc)
    : handles_(context), pushConstantSize_(desc.pushConstantSize), name_(desc.name) {
    if (desc.pushConstantSize % 4 != 0 || desc.pushConstantSize > context.limits().maxPushConstantsSize)
        fail(Errc::InvalidArgument, "ComputePipeline '", desc.name, "': push-constant size ",
             desc.pushConstantSize, " must be a multiple of 4 and at most ",
             context.limits().maxPushConstantsSize);
    const DeviceFunctions& vk = context.vk();
    const VkDevice device = context.device();
    handles_.createLayout(std::span(&desc.bindings, 1), VK_SHADER_STAGE_COMPUTE_BIT, desc.pushConstantSize,
                          desc.name);

    std::vector<VkSpecializationMapEntry> entries;
    std::vector<std::uint32_t> values;
    for (const SpecConstant& constant : desc.specConstants) {
        entries.push_back({constant.id, static_cast<std::uint32_t>(values.size() * sizeof(std::uint32_t)),
                           sizeof(std::uint32_t)});
        values.push_back(constant.value);
    }
    VkSpecializationInfo specialization{};
    specialization.mapEntryCount = static_cast<std::uint32_t>(entries.size());
    specialization.pMapEntries = entries.data();
    specialization.dataSize = values.size() * sizeof(std::uint32_t);
    specialization.pData = values.data();

    const ShaderModule module(context, desc.spirv, concat("ComputePipeline '", desc.name, "'"));
    VkComputePipelineCreateInfo pipelineInfo{};
    pipelineInfo.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    pipelineInfo.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = module.handle();
    pipelineInfo.stage.pName = "main";
    pipelineInfo.stage.pSpecializationInfo = entries.empty() ? nullptr : &specialization;
    pipelineInfo.layout = handles_.layout;
    check(vk.vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &handles_.pipeline),
          concat("vkCreateComputePipelines (", desc.name, ")"));

    context.setDebugName(VK_OBJECT_TYPE_PIPELINE, handles_.pipeline, desc.name);
}

void ComputePipeline::writeSet(VkDescriptorSet set, std::span<const DescriptorWrite> writes) const {
    writeDescriptorSet(*handles_.context, set, writes);
}

void ComputePipeline::bind(VkCommandBuffer cmd, VkDescriptorSet set,
                           std::span<const std::byte> pushData) const {
    LF_ASSERT(pushData.size() == pushConstantSize_, "ComputePipeline '", name_, "': ", pushData.size(),
              " bytes of push constants, the layout has ", pushConstantSize_);
    const DeviceFunctions& vk = handles_.context->vk();
    vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, handles_.pipeline);
    if (set != VK_NULL_HANDLE)
        vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, handles_.layout, 0, 1, &set, 0,
                                   nullptr);
    if (!pushData.empty())
        vk.vkCmdPushConstants(cmd, handles_.layout, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                              static_cast<std::uint32_t>(pushData.size()), pushData.data());
}

void ComputePipeline::dispatch(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData,
                               std::uint32_t groupsX, std::uint32_t groupsY, std::uint32_t groupsZ) const {
    bind(cmd, set, pushData);
    handles_.context->vk().vkCmdDispatch(cmd, groupsX, groupsY, groupsZ);
}

void ComputePipeline::dispatchIndirect(VkCommandBuffer cmd, VkDescriptorSet set,
                                       std::span<const std::byte> pushData, VkBuffer args,
                                       VkDeviceSize offset) const {
    bind(cmd, set, pushData);
    handles_.context->vk().vkCmdDispatchIndirect(cmd, args, offset);
}

} // namespace lf::gpu
