#include "Node/CompositePass/CompositePass.hpp"

#include "Gpu/Descriptors.hpp"
#include "Node/NodeAsset.hpp"
#include "lf_node_shaders/Shaders.hpp"

namespace lf::node {

namespace {

gpu::RenderPass makeRenderPass(const gpu::Context& context, const CompileDesc& desc) {
    return gpu::RenderPass(
        context, gpu::RenderPassDesc::drawOver(desc.colourFormat, desc.depthFormat, "lf::node composite"));
}

} // namespace

const std::vector<gpu::BindingDesc>& CompositePass::bindings() {
    static const std::vector<gpu::BindingDesc> kBindings{
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, // views
        {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER},         // ProxyRays
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, // the focus map
        {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},         // view -> slot table
    };
    return kBindings;
}

CompositePass::CompositePass(const gpu::Context& context, const CompileDesc& desc)
    : context_(&context), compiled_(desc), linear_(context, gpu::Filter::Linear, "lf::node view sampler"),
      nearest_(context, gpu::Filter::Nearest, "lf::node map sampler"),
      renderPass_(makeRenderPass(context, desc)) {
    gpu::GraphicsPipelineDesc pipeline;
    pipeline.vertexSpirv = shaders::lf_node_shaders::spirv("node_composite_vs");
    pipeline.fragmentSpirv = shaders::lf_node_shaders::spirv("node_composite_fs");
    pipeline.sets = {bindings()};
    pipeline.pushConstantSize = sizeof(shader::CompositeParams);
    pipeline.renderPass = &renderPass_;
    pipeline.depthTest = true;
    pipeline.depthWrite = true;
    pipeline.depthCompare =
        desc.depth == DepthConvention::Standard ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_GREATER;
    pipeline.alphaBlend = true;
    pipeline.name = "lf::node composite";
    pipeline_ = gpu::GraphicsPipeline(context, pipeline);
}

shader::CompositeParams CompositePass::params(const FocusSettings& focus) const {
    shader::CompositeParams p{};
    p.edges = int(focus.edges);
    p.blendSigma = focus.blendSigma;
    return p;
}

void CompositePass::writeSet(CompositeItem& item, gpu::DescriptorAllocator& sets) const {
    const ItemBuffers& b = item.buffers;
    const gpu::DescriptorWrite writes[] = {
        gpu::DescriptorWrite::sampledImage(0, item.asset->views(), linear_),
        gpu::DescriptorWrite::uniformBuffer(1, *b.buffer, b.raysOffset, sizeof(shader::ProxyRays)),
        gpu::DescriptorWrite::sampledImage(2, *item.focusMap, nearest_),
        gpu::DescriptorWrite::storageBuffer(3, *b.buffer, b.tableOffset, b.tableBytes),
    };
    item.set = sets.allocate();
    gpu::writeDescriptorSet(*context_, item.set, writes);
}

gpu::Framebuffer CompositePass::framebuffer(const ViewTarget& view) const {
    const VkImageView attachments[] = {view.colour, view.depth};
    return gpu::Framebuffer(*context_, renderPass_, attachments, view.extent.width, view.extent.height);
}

void CompositePass::prepare(VkCommandBuffer cmd, CompositeItem& item) {
    item.focusMap->transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
}

void CompositePass::record(VkCommandBuffer cmd, const gpu::Framebuffer& framebuffer,
                           const ScreenRect& viewport, std::span<const CompositeItem> items) const {
    renderPass_.begin(
        cmd, framebuffer.handle(),
        {{viewport.x, viewport.y}, {std::uint32_t(viewport.width), std::uint32_t(viewport.height)}});
    const VkViewport vp{
        float(viewport.x), float(viewport.y), float(viewport.width), float(viewport.height), 0.0f, 1.0f};
    for (const CompositeItem& item : items) {
        const VkRect2D scissor{{item.rect.x, item.rect.y},
                               {std::uint32_t(item.rect.width), std::uint32_t(item.rect.height)}};
        pipeline_.draw(cmd, item.set, std::as_bytes(std::span(&item.params, 1)), vp, scissor, 3);
    }
    renderPass_.end(cmd);
}

} // namespace lf::node
