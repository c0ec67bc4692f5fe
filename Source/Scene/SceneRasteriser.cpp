#include "Scene/SceneRasteriser.hpp"

#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Transfer.hpp"
#include "lf_scene_shaders/Shaders.hpp"
#include "scene_shared.h"

#include <array>

namespace lf::scene {
namespace {

VkShaderModule shaderModule(const gpu::Context& context, std::string_view name) {
    const std::span<const std::uint32_t> words = shaders::lf_scene_shaders::spirv(name);
    VkShaderModuleCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    info.codeSize = words.size_bytes();
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    gpu::check(context.vk().vkCreateShaderModule(context.device(), &info, nullptr, &module),
               "vkCreateShaderModule");
    return module;
}

VkDescriptorSetLayout setLayout(const gpu::Context& context,
                                std::span<const VkDescriptorSetLayoutBinding> bindings) {
    VkDescriptorSetLayoutCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    info.bindingCount = std::uint32_t(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    gpu::check(context.vk().vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout),
               "vkCreateDescriptorSetLayout");
    return layout;
}

VkAttachmentDescription attachment(VkFormat format, VkImageLayout finalLayout) {
    VkAttachmentDescription description{};
    description.format = format;
    description.samples = VK_SAMPLE_COUNT_1_BIT;
    description.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    description.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    description.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    description.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    description.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    description.finalLayout = finalLayout;
    return description;
}

constexpr VkPipelineStageFlags kAttachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                   VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                   VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags kAttachmentWrites =
    VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

} // namespace

SceneRasteriser::SceneRasteriser(gpu::Context& context, const Scene& scene)
    : context_(&context), scene_(&scene), graphics_(loadGraphicsFunctions(context)) {
    try {
        createRenderPass();
        const std::array<VkDescriptorSetLayoutBinding, 3> frameBindings{{
            {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
             VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
            {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
            {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        }};
        const std::array<VkDescriptorSetLayoutBinding, 1> materialBindings{
            {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}}};
        frameLayout_ = setLayout(context, frameBindings);
        materialLayout_ = setLayout(context, materialBindings);
        createPipelines();
        resources_ = std::make_unique<SceneResources>(context, scene, frameLayout_, materialLayout_);
    } catch (...) {
        destroy();
        throw;
    }
}

SceneRasteriser::~SceneRasteriser() {
    destroy();
}

void SceneRasteriser::destroy() noexcept {
    resources_.reset();
    const VkDevice device = context_->device();
    const gpu::DeviceFunctions& vk = context_->vk();
    if (culled_)
        vk.vkDestroyPipeline(device, culled_, nullptr);
    if (doubleSided_)
        vk.vkDestroyPipeline(device, doubleSided_, nullptr);
    if (pipelineLayout_)
        vk.vkDestroyPipelineLayout(device, pipelineLayout_, nullptr);
    if (frameLayout_)
        vk.vkDestroyDescriptorSetLayout(device, frameLayout_, nullptr);
    if (materialLayout_)
        vk.vkDestroyDescriptorSetLayout(device, materialLayout_, nullptr);
    if (renderPass_)
        context_->vk().vkDestroyRenderPass(device, renderPass_, nullptr);
    culled_ = doubleSided_ = VK_NULL_HANDLE;
    pipelineLayout_ = VK_NULL_HANDLE;
    frameLayout_ = materialLayout_ = VK_NULL_HANDLE;
    renderPass_ = VK_NULL_HANDLE;
}

void SceneRasteriser::createRenderPass() {
    const std::array<VkAttachmentDescription, 3> attachments{
        attachment(kColourFormat, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
        attachment(kPositionFormat, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
        attachment(kDepthFormat, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL)};
    const std::array<VkAttachmentReference, 2> colourRefs{
        {{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}, {1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}}};
    const VkAttachmentReference depthRef{2, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = std::uint32_t(colourRefs.size());
    subpass.pColorAttachments = colourRefs.data();
    subpass.pDepthStencilAttachment = &depthRef;
    // Before: whatever read or wrote the target last (a readback, a later pass of the previous frame).
    // After: a host pass (the light field node) or a transfer reads or writes the attachments.
    const std::array<VkSubpassDependency, 2> dependencies{{
        {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, kAttachmentStages,
         VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT,
         kAttachmentWrites | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT, 0},
        {0, VK_SUBPASS_EXTERNAL, kAttachmentStages, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, kAttachmentWrites,
         VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT, 0},
    }};
    VkRenderPassCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    info.attachmentCount = std::uint32_t(attachments.size());
    info.pAttachments = attachments.data();
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = std::uint32_t(dependencies.size());
    info.pDependencies = dependencies.data();
    gpu::check(context_->vk().vkCreateRenderPass(context_->device(), &info, nullptr, &renderPass_),
               "vkCreateRenderPass");
}

void SceneRasteriser::createPipelines() {
    const std::array<VkDescriptorSetLayout, 2> layouts{frameLayout_, materialLayout_};
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                   sizeof(shader::ScenePush)};
    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = std::uint32_t(layouts.size());
    layoutInfo.pSetLayouts = layouts.data();
    layoutInfo.pushConstantRangeCount = 1;
    layoutInfo.pPushConstantRanges = &push;
    gpu::check(
        context_->vk().vkCreatePipelineLayout(context_->device(), &layoutInfo, nullptr, &pipelineLayout_),
        "vkCreatePipelineLayout");

    const VkShaderModule vertex = shaderModule(*context_, "mesh_vertex");
    const VkShaderModule fragment = shaderModule(*context_, "mesh_fragment");
    std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
    for (auto& stage : stages)
        stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vertex;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = fragment;
    stages[1].pName = "main";

    const VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    const std::array<VkVertexInputAttributeDescription, 3> attributes{{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
    }};
    VkPipelineVertexInputStateCreateInfo vertexInput{};
    vertexInput.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
    vertexInput.vertexBindingDescriptionCount = 1;
    vertexInput.pVertexBindingDescriptions = &binding;
    vertexInput.vertexAttributeDescriptionCount = std::uint32_t(attributes.size());
    vertexInput.pVertexAttributeDescriptions = attributes.data();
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
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE; // glTF winding; the projection keeps it on screen
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{};
    multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{};
    depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_TRUE;
    depth.depthCompareOp = VK_COMPARE_OP_LESS;
    std::array<VkPipelineColorBlendAttachmentState, 2> blendAttachments{};
    for (auto& blend : blendAttachments)
        blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                               VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend{};
    blend.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
    blend.attachmentCount = std::uint32_t(blendAttachments.size());
    blend.pAttachments = blendAttachments.data();
    const std::array<VkDynamicState, 2> dynamicStates{VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{};
    dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
    dynamic.dynamicStateCount = std::uint32_t(dynamicStates.size());
    dynamic.pDynamicStates = dynamicStates.data();

    VkGraphicsPipelineCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
    info.stageCount = std::uint32_t(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = pipelineLayout_;
    info.renderPass = renderPass_;
    VkResult result = VK_SUCCESS;
    raster.cullMode = VK_CULL_MODE_BACK_BIT;
    result = context_->vk().vkCreateGraphicsPipelines(context_->device(), VK_NULL_HANDLE, 1, &info, nullptr,
                                                      &culled_);
    if (result == VK_SUCCESS) {
        raster.cullMode = VK_CULL_MODE_NONE;
        result = context_->vk().vkCreateGraphicsPipelines(context_->device(), VK_NULL_HANDLE, 1, &info,
                                                          nullptr, &doubleSided_);
    }
    context_->vk().vkDestroyShaderModule(context_->device(), vertex, nullptr);
    context_->vk().vkDestroyShaderModule(context_->device(), fragment, nullptr);
    gpu::check(result, "vkCreateGraphicsPipelines (scene rasteriser)");
}

std::unique_ptr<RenderTarget> SceneRasteriser::createTarget(std::uint32_t width, std::uint32_t height) const {
    return std::make_unique<RenderTarget>(*context_, renderPass_, width, height);
}

void SceneRasteriser::record(VkCommandBuffer cmd, RenderTarget& target, const Camera& camera,
                             const std::vector<glm::mat4>& world, const Lighting& lighting) {
    if (world.size() != scene_->nodes.size())
        fail("SceneRasteriser::record: ", world.size(), " node matrices for ", scene_->nodes.size(),
             " nodes");
    const float aspect = float(target.width()) / float(target.height());
    shader::SceneFrame frame{};
    frame.view = camera.view();
    frame.viewProjection = camera.projection(aspect) * frame.view;
    frame.cameraPosition = glm::vec4(camera.position(), 1.0f);
    frame.lightDirection = glm::vec4(glm::normalize(lighting.direction), 0.0f);
    frame.lightColour = glm::vec4(lighting.colour, 0.0f);
    frame.ambient = glm::vec4(lighting.ambient, 0.0f);
    frame.skyColour = glm::vec4(lighting.sky, 0.0f);
    frame.groundColour = glm::vec4(lighting.ground, 0.0f);
    resources_->frameBuffer().write(std::as_bytes(std::span(&frame, 1)));
    const std::vector<DrawItem>& draws = resources_->draws();
    std::vector<shader::SceneDraw> matrices(draws.size());
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const glm::mat4& model = world[std::size_t(draws[i].node)];
        matrices[i] = {model, glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))))};
    }
    if (!matrices.empty())
        resources_->drawBuffer().write(std::as_bytes(std::span(matrices)));

    std::array<VkClearValue, 3> clears{};
    clears[0].color = {{lighting.clear.r, lighting.clear.g, lighting.clear.b, lighting.clear.a}};
    clears[1].color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    clears[2].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    begin.renderPass = renderPass_;
    begin.framebuffer = target.framebuffer();
    begin.renderArea = {{0, 0}, {target.width(), target.height()}};
    begin.clearValueCount = std::uint32_t(clears.size());
    begin.pClearValues = clears.data();
    context_->vk().vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    const VkViewport viewport{0.0f, 0.0f, float(target.width()), float(target.height()), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, {target.width(), target.height()}};
    context_->vk().vkCmdSetViewport(cmd, 0, 1, &viewport);
    context_->vk().vkCmdSetScissor(cmd, 0, 1, &scissor);
    if (!draws.empty()) {
        const VkBuffer vertexBuffer = resources_->vertexBuffer();
        const VkDeviceSize offset = 0;
        graphics_.vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
        graphics_.vkCmdBindIndexBuffer(cmd, resources_->indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
        const gpu::DeviceFunctions& vk = context_->vk();
        const VkDescriptorSet frameSet = resources_->frameSet();
        VkPipeline bound = VK_NULL_HANDLE;
        for (std::size_t i = 0; i < draws.size(); ++i) {
            const DrawItem& draw = draws[i];
            const VkPipeline pipeline = draw.doubleSided ? doubleSided_ : culled_;
            if (pipeline != bound) {
                vk.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
                vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1,
                                           &frameSet, 0, nullptr);
                bound = pipeline;
            }
            const VkDescriptorSet materialSet = resources_->materialSet(draw.material);
            vk.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 1, 1,
                                       &materialSet, 0, nullptr);
            const shader::ScenePush push{std::uint32_t(i), draw.material};
            vk.vkCmdPushConstants(cmd, pipelineLayout_,
                                  VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push),
                                  &push);
            graphics_.vkCmdDrawIndexed(cmd, draw.primitive.indexCount, 1, draw.primitive.firstIndex,
                                       draw.primitive.vertexOffset, 0);
        }
    }
    context_->vk().vkCmdEndRenderPass(cmd);
    const gpu::ImageState attachmentState{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                          VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                          VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT};
    target.colour().assumeState(attachmentState);
    target.position().assumeState(attachmentState);
}

RenderedFrame SceneRasteriser::render(RenderTarget& target, const Camera& camera,
                                      const std::vector<glm::mat4>& world, const Lighting& lighting,
                                      bool readPositions) {
    context_->submitAndWait([&](VkCommandBuffer cmd) { record(cmd, target, camera, world, lighting); });
    RenderedFrame frame;
    frame.colour = gpu::readbackRGBA8(*context_, target.colour());
    if (readPositions)
        frame.position = gpu::readbackFloat(*context_, target.position());
    return frame;
}

} // namespace lf::scene
