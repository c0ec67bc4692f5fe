#include "Gpu/PipelineHandles.hpp"

#include "Core/Assert.hpp"
#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <utility>

namespace lf::gpu {

PipelineHandles::PipelineHandles(PipelineHandles&& other) noexcept
    : context(std::exchange(other.context, nullptr)), setLayouts(std::exchange(other.setLayouts, {})),
      setBindings(std::exchange(other.setBindings, {})), layout(std::exchange(other.layout, VK_NULL_HANDLE)),
      pipeline(std::exchange(other.pipeline, VK_NULL_HANDLE)) {}

PipelineHandles& PipelineHandles::operator=(PipelineHandles&& other) noexcept {
    if (this != &other) {
        reset();
        context = std::exchange(other.context, nullptr);
        setLayouts = std::exchange(other.setLayouts, {});
        setBindings = std::exchange(other.setBindings, {});
        layout = std::exchange(other.layout, VK_NULL_HANDLE);
        pipeline = std::exchange(other.pipeline, VK_NULL_HANDLE);
    }
    return *this;
}

void PipelineHandles::createLayout(std::span<const std::vector<BindingDesc>> sets, VkShaderStageFlags stages,
                                   std::uint32_t pushConstantSize, const std::string& name) {
    const DeviceFunctions& vk = context->vk();
    for (const std::vector<BindingDesc>& bindings : sets) {
        std::vector<VkDescriptorSetLayoutBinding> layoutBindings;
        for (const BindingDesc& binding : bindings)
            layoutBindings.push_back({binding.binding, binding.type, binding.count,
                                      binding.stages ? binding.stages : stages, nullptr});
        VkDescriptorSetLayoutCreateInfo setInfo{};
        setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
        setInfo.bindingCount = static_cast<std::uint32_t>(layoutBindings.size());
        setInfo.pBindings = layoutBindings.data();
        VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
        check(vk.vkCreateDescriptorSetLayout(context->device(), &setInfo, nullptr, &setLayout),
              concat("vkCreateDescriptorSetLayout (", name, ")"));
        setLayouts.push_back(setLayout);
        setBindings.push_back(bindings);
        context->setDebugName(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, setLayout, name);
    }

    const VkPushConstantRange pushRange{stages, 0, pushConstantSize};
    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = static_cast<std::uint32_t>(setLayouts.size());
    layoutInfo.pSetLayouts = setLayouts.data();
    layoutInfo.pushConstantRangeCount = pushConstantSize > 0 ? 1 : 0;
    layoutInfo.pPushConstantRanges = &pushRange;
    check(vk.vkCreatePipelineLayout(context->device(), &layoutInfo, nullptr, &layout),
          concat("vkCreatePipelineLayout (", name, ")"));
    context->setDebugName(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout, name);
}

void PipelineHandles::reset() noexcept {
    if (!context)
        return;
    const DeviceFunctions& vk = context->vk();
    if (pipeline != VK_NULL_HANDLE)
        vk.vkDestroyPipeline(context->device(), pipeline, nullptr);
    if (layout != VK_NULL_HANDLE)
        vk.vkDestroyPipelineLayout(context->device(), layout, nullptr);
    for (VkDescriptorSetLayout setLayout : setLayouts)
        vk.vkDestroyDescriptorSetLayout(context->device(), setLayout, nullptr);
    pipeline = VK_NULL_HANDLE;
    layout = VK_NULL_HANDLE;
    setLayouts.clear();
    setBindings.clear();
}

VkDescriptorSet PipelineHandles::allocateSet(DescriptorArena& sets, std::size_t set,
                                             std::span<const DescriptorWrite> writes) const {
    LF_ASSERT(set < setLayouts.size(), "a set ", set, " of a pipeline with ", setLayouts.size(),
              " set layouts");
    return sets.allocate(setLayouts[set], setBindings[set], writes);
}

} // namespace lf::gpu
