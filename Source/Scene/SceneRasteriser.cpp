#include "Scene/SceneRasteriser.hpp"

#include "Core/Error.hpp"
#include "Gpu/Transfer.hpp"
#include "lf_scene_shaders/Shaders.hpp"
#include "scene_shared.h"

#include <array>

namespace lf::scene {
namespace {

constexpr VkShaderStageFlags kVertex = VK_SHADER_STAGE_VERTEX_BIT;
constexpr VkShaderStageFlags kFragment = VK_SHADER_STAGE_FRAGMENT_BIT;

// Colour, world position + view depth, depth; all cleared, then read by a later pass (a light field node)
// or a transfer.
gpu::RenderPassDesc renderPassDesc() {
    gpu::RenderPassDesc desc;
    desc.colours = {gpu::AttachmentDesc::cleared(kColourFormat, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL),
                    gpu::AttachmentDesc::cleared(kPositionFormat, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL)};
    desc.depth = gpu::AttachmentDesc::cleared(kDepthFormat, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    desc.externalDependencies = true;
    desc.name = "lf::scene rasteriser";
    return desc;
}

gpu::GraphicsPipelineDesc pipelineDesc(const gpu::RenderPass& renderPass, VkCullModeFlags cullMode,
                                       const char* name) {
    return {
        .vertexSpirv = shaders::lf_scene_shaders::spirv("mesh_vertex"),
        .fragmentSpirv = shaders::lf_scene_shaders::spirv("mesh_fragment"),
        .sets =
            {// set 0: the frame's uniforms, the draws' matrices, the material table
             {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kVertex | kFragment},
              {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kVertex},
              {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, kFragment}},
             // set 1: the material's base colour texture
             {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kFragment}}},
        .pushConstantSize = sizeof(shader::ScenePush),
        .renderPass = &renderPass,
        .vertexBindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}},
        .vertexAttributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
                             {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
                             {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)}},
        .cullMode = cullMode,
        .frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE, // glTF winding; the projection keeps it on screen
        .depthTest = true,
        .depthWrite = true,
        .depthCompare = VK_COMPARE_OP_LESS,
        .name = name,
    };
}

} // namespace

SceneRasteriser::SceneRasteriser(gpu::Context& context, const Scene& scene)
    : context_(&context), scene_(&scene), renderPass_(context, renderPassDesc()),
      culled_(context, pipelineDesc(renderPass_, VK_CULL_MODE_BACK_BIT, "lf::scene culled")),
      doubleSided_(context, pipelineDesc(renderPass_, VK_CULL_MODE_NONE, "lf::scene double-sided")),
      resources_(context, scene, culled_) {}

std::unique_ptr<RenderTarget> SceneRasteriser::createTarget(std::uint32_t width, std::uint32_t height) const {
    return std::make_unique<RenderTarget>(*context_, renderPass_, width, height);
}

void SceneRasteriser::record(VkCommandBuffer cmd, RenderTarget& target, const Camera& camera,
                             const std::vector<glm::mat4>& world, const Lighting& lighting) {
    if (world.size() != scene_->nodes.size())
        fail(Errc::InvalidArgument, "SceneRasteriser::record: ", world.size(), " node matrices for ",
             scene_->nodes.size(), " nodes");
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
    resources_.frameBuffer().write(std::as_bytes(std::span(&frame, 1)));
    const std::vector<DrawItem>& draws = resources_.draws();
    std::vector<shader::SceneDraw> matrices(draws.size());
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const glm::mat4& model = world[std::size_t(draws[i].node)];
        matrices[i] = {model, glm::mat4(glm::transpose(glm::inverse(glm::mat3(model))))};
    }
    if (!matrices.empty())
        resources_.drawBuffer().write(std::as_bytes(std::span(matrices)));

    std::array<VkClearValue, 3> clears{};
    clears[0].color = {{lighting.clear.r, lighting.clear.g, lighting.clear.b, lighting.clear.a}};
    clears[1].color = {{0.0f, 0.0f, 0.0f, 0.0f}};
    clears[2].depthStencil = {1.0f, 0};
    const VkRect2D area{{0, 0}, {target.width(), target.height()}};
    renderPass_.begin(cmd, target.framebuffer(), area, clears);
    const gpu::DeviceFunctions& vk = context_->vk();
    const VkViewport viewport{0.0f, 0.0f, float(target.width()), float(target.height()), 0.0f, 1.0f};
    vk.vkCmdSetViewport(cmd, 0, 1, &viewport);
    vk.vkCmdSetScissor(cmd, 0, 1, &area);
    if (!draws.empty()) {
        const VkBuffer vertexBuffer = resources_.vertexBuffer();
        const VkDeviceSize offset = 0;
        vk.vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
        vk.vkCmdBindIndexBuffer(cmd, resources_.indexBuffer(), 0, VK_INDEX_TYPE_UINT32);
        const gpu::GraphicsPipeline* bound = nullptr;
        for (std::size_t i = 0; i < draws.size(); ++i) {
            const DrawItem& draw = draws[i];
            const gpu::GraphicsPipeline& pipeline = draw.doubleSided ? doubleSided_ : culled_;
            if (&pipeline != bound) {
                pipeline.bind(cmd);
                pipeline.bindSet(cmd, 0, resources_.frameSet());
                bound = &pipeline;
            }
            pipeline.bindSet(cmd, 1, resources_.materialSet(draw.material));
            pipeline.push(cmd, shader::ScenePush{std::uint32_t(i), draw.material});
            vk.vkCmdDrawIndexed(cmd, draw.primitive.indexCount, 1, draw.primitive.firstIndex,
                                draw.primitive.vertexOffset, 0);
        }
    }
    renderPass_.end(cmd);
    const gpu::ImageState attachmentState{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                          VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                          VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT};
    target.colour().assumeState(attachmentState);
    target.position().assumeState(attachmentState);
    target.depth().assumeState({VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                                VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT,
                                VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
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
