#include "Gpu/ComputePipeline.hpp"

#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/ShaderModule.hpp"

#include <utility>

namespace lf::gpu {

ComputePipeline::ComputePipeline(const Context& context, const ComputePipelineDesc& desc)
    : context_(&context), pushConstantSize_(desc.pushConstantSize), name_(desc.name) {
    if (desc.pushConstantSize % 4 != 0 || desc.pushConstantSize > context.limits().maxPushConstantsSize)
        fail("ComputePipeline '", desc.name, "': push-constant size ", desc.pushConstantSize,
             " must be a multiple of 4 and at most ", context.limits().maxPushConstantsSize);
    const DeviceFunctions& vk = context.vk();
    const VkDevice device = context.device();
    try {
        createPipelineLayout(context, desc.bindings, VK_SHADER_STAGE_COMPUTE_BIT, desc.pushConstantSize,
                             setLayout_, layout_);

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
        pipelineInfo.layout = layout_;
        check(vk.vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline_),
              concat("vkCreateComputePipelines (", desc.name, ")"));

        if (!desc.bindings.empty())
            descriptors_ = DescriptorAllocator(context, setLayout_, desc.bindings, desc.maxSets);
    } catch (...) {
        release();
        throw;
    }
    context.setDebugName(VK_OBJECT_TYPE_PIPELINE, pipeline_, desc.name);
    context.setDebugName(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout_, desc.name);
    context.setDebugName(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, setLayout_, desc.name);
}

ComputePipeline::~ComputePipeline() {
    release();
}

ComputePipeline::ComputePipeline(ComputePipeline&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      setLayout_(std::exchange(other.setLayout_, VK_NULL_HANDLE)),
      layout_(std::exchange(other.layout_, VK_NULL_HANDLE)),
      pipeline_(std::exchange(other.pipeline_, VK_NULL_HANDLE)), descriptors_(std::move(other.descriptors_)),
      pushConstantSize_(other.pushConstantSize_), name_(std::move(other.name_)) {}

ComputePipeline& ComputePipeline::operator=(ComputePipeline&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        setLayout_ = std::exchange(other.setLayout_, VK_NULL_HANDLE);
        layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
        pipeline_ = std::exchange(other.pipeline_, VK_NULL_HANDLE);
        descriptors_ = std::move(other.descriptors_);
        pushConstantSize_ = other.pushConstantSize_;
        name_ = std::move(other.name_);
    }
    return *this;
}

void ComputePipeline::release() noexcept {
    descriptors_ = DescriptorAllocator();
    if (!context_)
        return;
    const DeviceFunctions& vk = context_->vk();
    if (pipeline_ != VK_NULL_HANDLE)
        vk.vkDestroyPipeline(context_->device(), pipeline_, nullptr);
    if (layout_ != VK_NULL_HANDLE)
        vk.vkDestroyPipelineLayout(context_->device(), layout_, nullptr);
    if (setLayout_ != VK_NULL_HANDLE)
        vk.vkDestroyDescriptorSetLayout(context_->device(), setLayout_, nullptr);
    pipeline_ = VK_NULL_HANDLE;
    layout_ = VK_NULL_HANDLE;
    setLayout_ = VK_NULL_HANDLE;
}

VkDescriptorSet ComputePipeline::allocateSet(std::span<const DescriptorWrite> writes) {
    const VkDescriptorSet set = allocateSet();
    writeSet(set, writes);
    return set;
}

void ComputePipeline::writeSet(VkDescriptorSet set, std::span<const DescriptorWrite> writes) const {
    writeDescriptorSet(*context_, set, writes);
}

void ComputePipeline::dispatch(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData,
                               std::uint32_t groupsX, std::uint32_t groupsY, std::uint32_t groupsZ) const {
    if (pushData.size() != pushConstantSize_)
        fail("ComputePipeline '", name_, "': ", pushData.size(), " bytes of push constants, the layout has ",
             pushConstantSize_);
    const DeviceFunctions& vk = context_->vk();
    vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    if (set != VK_NULL_HANDLE)
        vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set, 0, nullptr);
    if (!pushData.empty())
        vk.vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0,
                              static_cast<std::uint32_t>(pushData.size()), pushData.data());
    vk.vkCmdDispatch(cmd, groupsX, groupsY, groupsZ);
}

} // namespace lf::gpu
