#pragma once
// The node's composite pass (node_composite_vs.vert / node_composite_fs.frag beside this file): one render
// pass per camera over the host's colour and depth targets, one scissored full-viewport triangle per proxy
// instance. Each fragment finds its ray's coverage analytically, reads the instance's focus map, blends the
// views at that point and writes colour and depth, so the ordinary depth test composites the light field
// with the host's geometry. Inputs: the instance's ProxyRays block (shared with the focus pass) and its
// CompositeParams block (composite_params.h), both in the frame arena's buffer.
//
// Life cycle: made by compile() for the host's formats and depth convention; per frame writeSet() while the
// node plans (may throw) and record() while it records (commands only).
#include "Gpu/Context.hpp"
#include "Gpu/GraphicsPipeline.hpp"
#include "Gpu/RenderPass.hpp"
#include "Gpu/Sampler.hpp"
#include "Node/ColourHistory/ColourHistory.hpp"
#include "Node/FocusPass/FocusPass.hpp"
#include "Node/NodeTypes.hpp"
#include "composite_params.h"

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace lf::node {

// One instance seen by one camera, as the composite pass sees it.
struct CompositeItem {
    const NodeAsset* asset = nullptr;
    gpu::Image* focusMap = nullptr; // the focus (or filter) pass' result
    ScreenRect rect;                // scissor: the proxy's screen rectangle
    shader::CompositeParams params{};
    bool backdrop = false; // DepthMode::None: drawn first, without depth writes, where the host drew nothing
    bool levels = false;   // the asset has the views' level-of-detail chain
    bool viewDisparity = false; // each ray's focus chosen by the views' own disparity (params' tolerance > 0)
    ColourHistory* history = nullptr; // the instance's colour history for this camera, where it is on
    ItemBuffers buffers;
    VkDescriptorSet set = VK_NULL_HANDLE; // from writeSet
};

class CompositePass {
public:
    static constexpr std::uint32_t kSetsPerItem = 1;

    CompositePass(const gpu::Context& context, const CompileDesc& desc);

    // `history`: with the colour history's bindings (9-11, colour_history.glsl).
    static const std::vector<gpu::BindingDesc>& bindings(bool history = false);
    const CompileDesc& compiled() const { return compiled_; }

    shader::CompositeParams params(const FocusSettings& focus, DepthMode depth) const;

    // Builds the pipelines of assets with the level chain, and of the colour history, on first use (plan
    // time).
    void preparePipelines(const CompositeItem& item);
    // Allocates and writes the item's descriptor set (plan time: may throw).
    void writeSet(CompositeItem& item, gpu::DescriptorArena& sets) const;
    // A framebuffer over the camera's targets (plan time; kept by the frame until it completes).
    gpu::Framebuffer framebuffer(const ViewTarget& view) const;
    // Makes the item's focus map readable by the fragment stage, and its colour history ready (outside the
    // render pass).
    static void prepare(VkCommandBuffer cmd, CompositeItem& item);
    // One render pass over `viewport` of the framebuffer drawing every item, backdrops first (commands only).
    void record(VkCommandBuffer cmd, const gpu::Framebuffer& framebuffer, const ScreenRect& viewport,
                std::span<const CompositeItem> items) const;

private:
    const gpu::Context* context_;
    CompileDesc compiled_;
    gpu::Sampler linear_;
    gpu::Sampler nearest_;
    gpu::RenderPass renderPass_;
    struct Pipelines {
        gpu::GraphicsPipeline drawn;    // depth tested and written (exact and proxy depth)
        gpu::GraphicsPipeline backdrop; // depth tested against the cleared far value, not written
    };
    // By variant (variantOf): [0] for assets without the views' level chain (made at compile), [1] with it,
    // [2] and [3] the same with the colour history, [4]-[7] those with per-view disparity (made on first
    // use).
    std::array<std::optional<Pipelines>, 8> pipelines_;
};

} // namespace lf::node
