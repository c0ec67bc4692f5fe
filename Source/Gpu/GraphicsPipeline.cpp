#include "Gpu/GraphicsPipeline.hpp"

#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"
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
    : context_(&context), bindings_(desc.bindings), pushConstantSize_(desc.pushConstantSize),
      name_(desc.name) {
    if (desc.pushConstantSize % 4 != 0 || desc.pushConstantSize > context.limits().maxPushConstantsSize)
        fail("GraphicsPipeline '", desc.name, "': push-constant size ", desc.pushConstantSize,
             " must be a multiple of 4 and at most ", context.limits().maxPushConstantsSize);
    if (desc.renderPass == VK_NULL_HANDLE)
        fail("GraphicsPipeline '", desc.name, "': no render pass");
    const DeviceFunctions& vk = context.vk();
    const VkDevice device = context.device();
    try {
        createPipelineLayout(context, desc.bindings, kStages, desc.pushConstantSize, setLayout_, layout_);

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
        raster.cullMode = VK_CULL_MODE_NONE;
        raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        raster.lineWidth = 1.0f;
        VkPipelineMultisampleStateCreateInfo multisample{};
        multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
        VkPipelineDepthStencilStateCreateInfo depth{};
        depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
        depth.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
        depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
        depth.depthCompareOp = desc.depthCompare;
        const VkPipelineColorBlendAttachmentState blendAttachment = blendState(desc.alphaBlend);
        VkPipelineColorBlendStateCreateInfo blend{};
        blend.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
        blend.attachmentCount = 1;
        blend.pAttachments = &blendAttachment;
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
        info.layout = layout_;
        info.renderPass = desc.renderPass;
        check(vk.vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline_),
              concat("vkCreateGraphicsPipelines (", desc.name, ")"));
    } catch (...) {
        release();
        throw;
    }
    context.setDebugName(VK_OBJECT_TYPE_PIPELINE, pipeline_, desc.name);
    context.setDebugName(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout_, desc.name);
}

GraphicsPipeline::~GraphicsPipeline() {
    release();
}

GraphicsPipeline::GraphicsPipeline(GraphicsPipeline&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      setLayout_(std::exchange(other.setLayout_, VK_NULL_HANDLE)),
      layout_(std::exchange(other.layout_, VK_NULL_HANDLE)),
      pipeline_(std::exchange(other.pipeline_, VK_NULL_HANDLE)), bindings_(std::move(other.bindings_)),
      pushConstantSize_(other.pushConstantSize_), name_(std::move(other.name_)) {}

GraphicsPipeline& GraphicsPipeline::operator=(GraphicsPipeline&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        setLayout_ = std::exchange(other.setLayout_, VK_NULL_HANDLE);
        layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
        pipeline_ = std::exchange(other.pipeline_, VK_NULL_HANDLE);
        bindings_ = std::move(other.bindings_);
        pushConstantSize_ = other.pushConstantSize_;
        name_ = std::move(other.name_);
    }
    return *this;
}

void GraphicsPipeline::release() noexcept {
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

void GraphicsPipeline::draw(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData,
                            const VkViewport& viewport, const VkRect2D& scissor,
                            std::uint32_t vertexCount) const {
    if (pushData.size() != pushConstantSize_)
        fail("GraphicsPipeline '", name_, "': ", pushData.size(), " bytes of push constants, the layout has ",
             pushConstantSize_);
    const DeviceFunctions& vk = context_->vk();
    vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    if (set != VK_NULL_HANDLE)
        vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set, 0, nullptr);
    if (!pushData.empty())
        vk.vkCmdPushConstants(cmd, layout_, kStages, 0, static_cast<std::uint32_t>(pushData.size()),
                              pushData.data());
    vk.vkCmdSetViewport(cmd, 0, 1, &viewport);
    vk.vkCmdSetScissor(cmd, 0, 1, &scissor);
    vk.vkCmdDraw(cmd, vertexCount, 1, 0, 0);
}

} // namespace lf::gpu
