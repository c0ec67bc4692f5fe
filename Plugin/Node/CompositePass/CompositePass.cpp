#include "Node/CompositePass/CompositePass.hpp"

#include "Gpu/Descriptors.hpp"
#include "Node/NodeAsset.hpp"
#include "lf_node_shaders/Shaders.hpp"

#include <limits>
#include <string>

namespace lf::node {

namespace {

gpu::RenderPass makeRenderPass(const gpu::Context& context, const CompileDesc& desc) {
    return gpu::RenderPass(
        context, gpu::RenderPassDesc::drawOver(desc.colourFormat, desc.depthFormat, "lf::node composite"));
}

// The smallest step of a depth format near its far value: a depth that far from it still passes the test
// against a target cleared to it.
float farStep(VkFormat format, DepthConvention depth) {
    switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D16_UNORM_S8_UINT:
        return 1.0f / 65535.0f;
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D24_UNORM_S8_UINT:
        return 1.0f / 16777215.0f;
    default: // 32-bit float: the float below 1, or the smallest normal float above 0
        return depth == DepthConvention::Standard ? 0x1p-24f : std::numeric_limits<float>::min();
    }
}

// The fragment shader's variants (node_composite_fs.frag) by index: bit 0 the views' level chain, bit 1 the
// colour history, bit 2 per-view disparity (without it the per-ray focus choice is compiled out: lavapipe
// would run its candidates' reads on every ray even where the asset has none).
constexpr const char* kFragmentVariants[] = {"node_composite_fs",
                                             "node_composite_fs_levels",
                                             "node_composite_fs_history",
                                             "node_composite_fs_levels_history",
                                             "node_composite_fs_vd",
                                             "node_composite_fs_levels_vd",
                                             "node_composite_fs_history_vd",
                                             "node_composite_fs_levels_history_vd"};

std::size_t variantOf(const CompositeItem& item) {
    return (item.levels ? 1u : 0u) | (item.history ? 2u : 0u) | (item.viewDisparity ? 4u : 0u);
}

gpu::GraphicsPipeline makePipeline(const gpu::Context& context, const gpu::RenderPass& pass,
                                   const CompileDesc& desc, bool backdrop, std::size_t variant) {
    const bool levels = (variant & 1u) != 0;
    const bool history = (variant & 2u) != 0;
    const bool viewDisparity = (variant & 4u) != 0;
    const bool standard = desc.depth == DepthConvention::Standard;
    gpu::GraphicsPipelineDesc pipeline;
    pipeline.vertexSpirv = shaders::lf_node_shaders::spirv("node_composite_vs");
    pipeline.fragmentSpirv = shaders::lf_node_shaders::spirv(kFragmentVariants[variant]);
    pipeline.sets = {CompositePass::bindings(history)};
    pipeline.renderPass = &pass;
    pipeline.depthTest = true;
    pipeline.depthWrite = !backdrop;
    // A backdrop writes the far value itself, so it passes only where the target still holds it.
    pipeline.depthCompare = backdrop
                                ? (standard ? VK_COMPARE_OP_LESS_OR_EQUAL : VK_COMPARE_OP_GREATER_OR_EQUAL)
                                : (standard ? VK_COMPARE_OP_LESS : VK_COMPARE_OP_GREATER);
    pipeline.alphaBlend = true;
    pipeline.name = std::string(backdrop ? "lf::node composite (backdrop)" : "lf::node composite") +
                    (levels ? " with view levels" : "") + (history ? " with colour history" : "") +
                    (viewDisparity ? " with view disparity" : "");
    return gpu::GraphicsPipeline(context, pipeline);
}

} // namespace

const std::vector<gpu::BindingDesc>& CompositePass::bindings(bool history) {
    static const std::vector<gpu::BindingDesc> kBindings{
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, // views
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, // ProxyRays (storage: node_composite_fs.frag says why)
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, // the focus map
        {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},         // view -> slot table
        {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, // each view's own disparity (or a placeholder)
        {8, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER},         // CompositeParams
    };
    static const std::vector<gpu::BindingDesc> kWithHistory = [] {
        std::vector<gpu::BindingDesc> all = kBindings;
        all.push_back({9, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}); // the previous frame's colours
        all.push_back({10, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE});         // this frame's
        all.push_back({11, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER});        // HistoryParams
        return all;
    }();
    return history ? kWithHistory : kBindings;
}

CompositePass::CompositePass(const gpu::Context& context, const CompileDesc& desc)
    : context_(&context), compiled_(desc), linear_(context, gpu::Filter::Linear, "lf::node view sampler"),
      nearest_(context, gpu::Filter::Nearest, "lf::node map sampler"),
      renderPass_(makeRenderPass(context, desc)) {
    pipelines_[0] = Pipelines{makePipeline(context, renderPass_, desc, false, 0),
                              makePipeline(context, renderPass_, desc, true, 0)};
}

void CompositePass::preparePipelines(const CompositeItem& item) {
    const std::size_t variant = variantOf(item);
    if (pipelines_[variant])
        return;
    pipelines_[variant] = Pipelines{makePipeline(*context_, renderPass_, compiled_, false, variant),
                                    makePipeline(*context_, renderPass_, compiled_, true, variant)};
}

shader::CompositeParams CompositePass::params(const FocusSettings& focus, DepthMode depth) const {
    shader::CompositeParams p{};
    p.edges = int(focus.edges);
    p.blendSigma = focus.blendSigma;
    p.resampling = int(focus.resampling);
    p.depthMode = depth == DepthMode::Proxy  ? LF_NODE_DEPTH_PROXY
                  : depth == DepthMode::None ? LF_NODE_DEPTH_NONE
                                             : LF_NODE_DEPTH_EXACT;
    const bool standard = compiled_.depth == DepthConvention::Standard;
    const float step = farStep(compiled_.depthFormat, compiled_.depth);
    // Standard: near 0, far 1; reverse-Z: near 1, far 0 (also for an infinite far plane, whose points
    // approach 0 and never reach it).
    p.depthMin = standard ? 0.0f : step;
    p.depthMax = standard ? 1.0f - step : 1.0f;
    p.depthNear = standard ? 0.0f : 1.0f;
    if (depth == DepthMode::None)
        p.depthMin = p.depthMax = standard ? 1.0f : 0.0f;
    return p;
}

void CompositePass::writeSet(CompositeItem& item, gpu::DescriptorArena& sets) const {
    const ItemBuffers& b = item.buffers;
    std::vector<gpu::DescriptorWrite> writes{
        gpu::DescriptorWrite::sampledImage(0, item.asset->views(), linear_),
        gpu::DescriptorWrite::storageBuffer(1, *b.buffer, b.raysOffset, sizeof(shader::ProxyRays)),
        gpu::DescriptorWrite::sampledImage(2, *item.focusMap, nearest_),
        gpu::DescriptorWrite::storageBuffer(3, *b.buffer, b.tableOffset, b.tableBytes),
        gpu::DescriptorWrite::sampledImage(4, item.asset->viewDisparity(), nearest_),
        gpu::DescriptorWrite::storageBuffer(8, *b.buffer, b.compositeParamsOffset,
                                            sizeof(shader::CompositeParams)),
    };
    if (item.history) {
        writes.push_back(gpu::DescriptorWrite::sampledImage(9, item.history->previous(), nearest_));
        writes.push_back(gpu::DescriptorWrite::storageImage(10, item.history->current()));
        writes.push_back(gpu::DescriptorWrite::storageBuffer(11, *b.buffer, b.historyOffset,
                                                             sizeof(shader::HistoryParams)));
    }
    item.set = pipelines_[variantOf(item)]->drawn.allocateSet(sets, 0, writes);
}

gpu::Framebuffer CompositePass::framebuffer(const ViewTarget& view) const {
    const VkImageView attachments[] = {view.colour, view.depth};
    return gpu::Framebuffer(*context_, renderPass_, attachments, view.extent.width, view.extent.height);
}

void CompositePass::prepare(VkCommandBuffer cmd, CompositeItem& item) {
    // Compute too: the temporal prior reads the map in the next frame's focus pass.
    item.focusMap->transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                              VK_ACCESS_SHADER_READ_BIT);
    if (item.history)
        item.history->prepare(cmd);
}

void CompositePass::record(VkCommandBuffer cmd, const gpu::Framebuffer& framebuffer,
                           const ScreenRect& viewport, std::span<const CompositeItem> items) const {
    renderPass_.begin(
        cmd, framebuffer.handle(),
        {{viewport.x, viewport.y}, {std::uint32_t(viewport.width), std::uint32_t(viewport.height)}});
    const VkViewport vp{
        float(viewport.x), float(viewport.y), float(viewport.width), float(viewport.height), 0.0f, 1.0f};
    // Backdrops first: what is drawn over them with alpha (faded edges) blends with them.
    for (const bool backdrops : {true, false}) {
        for (const CompositeItem& item : items) {
            if (item.backdrop != backdrops)
                continue;
            const VkRect2D scissor{{item.rect.x, item.rect.y},
                                   {std::uint32_t(item.rect.width), std::uint32_t(item.rect.height)}};
            const Pipelines& pipelines = *pipelines_[variantOf(item)];
            (backdrops ? pipelines.backdrop : pipelines.drawn).draw(cmd, item.set, {}, vp, scissor, 3);
        }
    }
    renderPass_.end(cmd);
}

} // namespace lf::node
