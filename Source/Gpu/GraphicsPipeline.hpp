#pragma once
// A graphics pipeline for full-screen or screen-rectangle passes: no vertex input (positions come from
// gl_VertexIndex and descriptors), triangle list, no culling, dynamic viewport and scissor, an optional depth
// test/write and optional alpha blending. One descriptor set layout and one push-constant range, both visible
// to the vertex and fragment stages.
#include "Gpu/Descriptors.hpp"
#include "Gpu/PipelineHandles.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lf::gpu {

class Context;

struct GraphicsPipelineDesc {
    std::span<const std::uint32_t> vertexSpirv; // only read during construction
    std::span<const std::uint32_t> fragmentSpirv;
    std::vector<BindingDesc> bindings; // set 0
    std::uint32_t pushConstantSize = 0;
    VkRenderPass renderPass = VK_NULL_HANDLE; // subpass 0
    bool depthTest = false;
    bool depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    bool alphaBlend = false; // colour = src·α + dst·(1 − α); the destination alpha is kept
    std::string name;
};

class GraphicsPipeline {
public:
    GraphicsPipeline() = default;
    GraphicsPipeline(const Context& context, const GraphicsPipelineDesc& desc);
    GraphicsPipeline(GraphicsPipeline&& other) noexcept = default;
    GraphicsPipeline& operator=(GraphicsPipeline&& other) noexcept = default;
    GraphicsPipeline(const GraphicsPipeline&) = delete;
    GraphicsPipeline& operator=(const GraphicsPipeline&) = delete;

    VkPipeline handle() const { return handles_.pipeline; }
    VkPipelineLayout layout() const { return handles_.layout; }
    VkDescriptorSetLayout setLayout() const { return handles_.setLayout; }
    const std::vector<BindingDesc>& bindings() const { return bindings_; }
    bool valid() const { return handles_.pipeline != VK_NULL_HANDLE; }

    // Binds the pipeline and set, pushes `pushData`, sets the viewport and scissor and draws `vertexCount`
    // vertices. Must be recorded inside a render pass compatible with the one the pipeline was made for.
    void draw(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData,
              const VkViewport& viewport, const VkRect2D& scissor, std::uint32_t vertexCount) const;

private:
    PipelineHandles handles_;
    std::vector<BindingDesc> bindings_;
    std::uint32_t pushConstantSize_ = 0;
    std::string name_;
};

} // namespace lf::gpu
