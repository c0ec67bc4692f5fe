#include "Gpu/GraphicsPipeline.hpp"

#include "Core/Assert.hpp"
#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/RenderPass.hpp"
#include "Gpu/ShaderModule.hpp"

#include <utility>

namespace lf::gpu {

namespace {

constexpr VkShaderStageFlags kStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

VkPipelineColorBlendAttachmentState blendState(bool alphaBlend) {
    VkPipelineColorBlendAttachmentState blend{};
    blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                           VK_COLOR_COMPONENT_A_BIT;
    blend.blendEnable = alphaBlend ? VK_TRUE : VK_FALSE;
    blend.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.colorBlendOp = VK_BLEND_OP_ADD;
    blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.alphaBlendOp = VK_BLEND_OP_ADD;
    return blend;
}

} // namespace

GraphicsPipeline::GraphicsPipeline(const Context& context, const GraphicsPipelineDesc& desc)
    : handles_(context), pushConstantSize_(desc.pushConstantSize), name_(desc.name) {
    if ((context.queueFlags() & VK_QUEUE_GRAPHICS_BIT) == 0)
        fail(Errc::Unsupported, "GraphicsPipeline '", desc.name, "' needs a graphics queue; queue family ",
             context.queueFamily(), " of ", context.deviceName(), " is compute only");
    if (desc.pushConstantSize % 4 != 0 || desc.pushConstantSize > context.limits().maxPushConstantsSize)
        fail(Errc::InvalidArgument, "GraphicsPipeline '", desc.name, "': push-constant size ",
             desc.pushConstantSize, " must be a multiple of 4 and at most ",
             context.limits().maxPushConstantsSize);
    if (!desc.renderPass || !desc.renderPass->valid())
        fail(Errc::InvalidArgument, "GraphicsPipeline '", desc.name, "': no render pass");
    const DeviceFunctions& vk = context.vk();
    const VkDevice device = context.device();
    handles_.createLayout(desc.sets, kStages, desc.pushConstantSize, desc.name);

    const std::string owner = concat("GraphicsPipeline '", desc.name, "'");
    const ShaderModule vertex(context, desc.vertexSpirv, owner + " vertex stage");
    const ShaderModule fragment(context, desc.fragmentSpirv, owner + " fragment stage");
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vertex.handle();
    stages[0].pName = "main";
    stages[1] = stages[0];
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = fragment.handle();

    VkPipelineVertexInputStateCreateInfo vertexInput{};
    vertexInput.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
    vertexInput.vertexBindingDescriptionCount = static_cast<std::uint32_t>(desc.vertexBindings.size());
    vertexInput.pVertexBindingDescriptions = desc.vertexBindings.data();
    vertexInput.vertexAttributeDescriptionCount = static_cast<std::uint32_t>(desc.vertexAttributes.size());
    vertexInput.pVertexAttributeDescriptions = desc.vertexAttributes.data();
    VkPipelineInputAssemblyStateCreateInfo assembly{};
    assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{};
    viewport.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{};
    raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = desc.cullMode;
    raster.frontFace = desc.frontFace;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{};
    multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{};
    depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
    depth.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = desc.depthCompare;
    const std::vector<VkPipelineColorBlendAttachmentState> blendAttachments(desc.renderPass->colourCount(),
                                                                            blendState(desc.alphaBlend));
    VkPipelineColorBlendStateCreateInfo blend{};
    blend.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
    blend.attachmentCount = static_cast<std::uint32_t>(blendAttachments.size());
    blend.pAttachments = blendAttachments.data();
    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{};
    dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    VkGraphicsPipelineCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = handles_.layout;
    info.renderPass = desc.renderPass->handle();
    check(vk.vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &handles_.pipeline),
          concat("vkCreateGraphicsPipelines (", desc.name, ")"));
    context.setDebugName(VK_OBJECT_TYPE_PIPELINE, handles_.pipeline, desc.name);
}

void GraphicsPipeline::bind(VkCommandBuffer cmd) const {
    handles_.context->vk().vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, handles_.pipeline);
}

void GraphicsPipeline::bindSet(VkCommandBuffer cmd, std::uint32_t index, VkDescriptorSet set) const {
    handles_.context->vk().vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, handles_.layout,
                                                   index, 1, &set, 0, nullptr);
}

void GraphicsPipeline::push(VkCommandBuffer cmd, std::span<const std::byte> pushData) const {
    LF_ASSERT(pushData.size() == pushConstantSize_, "GraphicsPipeline '", name_, "': ", pushData.size(),
              " bytes of push constants, the layout has ", pushConstantSize_);
    if (!pushData.empty())
        handles_.context->vk().vkCmdPushConstants(
            cmd, handles_.layout, kStages, 0, static_cast<std::uint32_t>(pushData.size()), pushData.data());
}

void GraphicsPipeline::draw(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData,
                            const VkViewport& viewport, const VkRect2D& scissor,
                            std::uint32_t vertexCount) const {
    const DeviceFunctions& vk = handles_.context->vk();
    bind(cmd);
    if (set != VK_NULL_HANDLE)
        bindSet(cmd, 0, set);
    push(cmd, pushData);
    vk.vkCmdSetViewport(cmd, 0, 1, &viewport);
    vk.vkCmdSetScissor(cmd, 0, 1, &scissor);
    vk.vkCmdDraw(cmd, vertexCount, 1, 0, 0);
}

} // namespace lf::gpu
