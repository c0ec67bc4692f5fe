#pragma once
// A graphics pipeline of a vertex and a fragment shader for subpass 0 of a RenderPass: optional vertex
// buffers (none: positions come from gl_VertexIndex and descriptors), triangle list, a cull mode, dynamic
// viewport and scissor, an optional depth test/write and optional alpha blending on every colour attachment.
// Any number of descriptor set layouts and one push-constant range, visible to both stages unless a binding
// names its own.
#include "Gpu/Descriptors.hpp"
#include "Gpu/PipelineHandles.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lf::gpu {

class Context;
class RenderPass;

struct GraphicsPipelineDesc {
    std::span<const std::uint32_t> vertexSpirv; // only read during construction
    std::span<const std::uint32_t> fragmentSpirv;
    std::vector<std::vector<BindingDesc>> sets; // sets[i]: the bindings of set i
    std::uint32_t pushConstantSize = 0;
    const RenderPass* renderPass = nullptr; // only read during construction; subpass 0
    std::vector<VkVertexInputBindingDescription> vertexBindings;
    std::vector<VkVertexInputAttributeDescription> vertexAttributes;
    VkCullModeFlags cullMode = VK_CULL_MODE_NONE;
    VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    bool depthTest = false;
    bool depthWrite = false;
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
    bool alphaBlend = false; // colour = src·α + dst·(1 − α); the destination alpha is kept
    std::string name;
};

class GraphicsPipeline {
public:
    GraphicsPipeline() = default;
    // Throws lf::Error when the context's queue cannot run graphics work, or creation fails (nothing it
    // created is left behind).
    GraphicsPipeline(const Context& context, const GraphicsPipelineDesc& desc);
    GraphicsPipeline(GraphicsPipeline&& other) noexcept = default;
    GraphicsPipeline& operator=(GraphicsPipeline&& other) noexcept = default;
    GraphicsPipeline(const GraphicsPipeline&) = delete;
    GraphicsPipeline& operator=(const GraphicsPipeline&) = delete;

    VkPipeline handle() const { return handles_.pipeline; }
    VkPipelineLayout layout() const { return handles_.layout; }
    VkDescriptorSetLayout setLayout(std::size_t set = 0) const { return handles_.setLayouts.at(set); }
    bool valid() const { return handles_.pipeline != VK_NULL_HANDLE; }
    // A set of layout `set` from `sets`, written with `writes`.
    VkDescriptorSet allocateSet(DescriptorArena& sets, std::size_t set,
                                std::span<const DescriptorWrite> writes = {}) const {
        return handles_.allocateSet(sets, set, writes);
    }

    // The steps of a draw, for passes that draw several times with one pipeline (vertex and index buffers and
    // vkCmdDraw* are the caller's). All must be recorded inside a render pass compatible with the pipeline's.
    void bind(VkCommandBuffer cmd) const;
    void bindSet(VkCommandBuffer cmd, std::uint32_t index, VkDescriptorSet set) const;
    void push(VkCommandBuffer cmd, std::span<const std::byte> pushData) const;
    template <typename Push>
    void push(VkCommandBuffer cmd, const Push& data) const {
        push(cmd, std::as_bytes(std::span(&data, 1)));
    }

    // Binds the pipeline and set 0, pushes `pushData`, sets the viewport and scissor and draws `vertexCount`
    // vertices.
    void draw(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData,
              const VkViewport& viewport, const VkRect2D& scissor, std::uint32_t vertexCount) const;

private:
    PipelineHandles handles_;
    std::uint32_t pushConstantSize_ = 0;
    std::string name_;
};

} // namespace lf::gpu
