#pragma once
// A render pass of one colour attachment and an optional depth attachment that draws over what is there:
// load and store both, each attachment in the same layout before and after (a node drawing into a host's
// targets leaves them in the layout it found them in). And a framebuffer over image views of such targets.
#include "Gpu/VulkanFunctions.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace lf::gpu {

class Context;

struct RenderPassDesc {
    VkFormat colourFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED; // UNDEFINED: no depth attachment
    VkImageLayout colourLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkImageLayout depthLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    std::string name;
};

class RenderPass {
public:
    RenderPass() = default;
    RenderPass(const Context& context, const RenderPassDesc& desc);
    ~RenderPass();
    RenderPass(RenderPass&& other) noexcept;
    RenderPass& operator=(RenderPass&& other) noexcept;
    RenderPass(const RenderPass&) = delete;
    RenderPass& operator=(const RenderPass&) = delete;

    VkRenderPass handle() const { return renderPass_; }
    bool hasDepth() const { return hasDepth_; }
    bool valid() const { return renderPass_ != VK_NULL_HANDLE; }

private:
    void release() noexcept;

    const Context* context_ = nullptr;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    bool hasDepth_ = false;
};

class Framebuffer {
public:
    Framebuffer() = default;
    // `attachments`: the colour view, then the depth view when the pass has one.
    Framebuffer(const Context& context, const RenderPass& pass, std::span<const VkImageView> attachments,
                std::uint32_t width, std::uint32_t height);
    ~Framebuffer();
    Framebuffer(Framebuffer&& other) noexcept;
    Framebuffer& operator=(Framebuffer&& other) noexcept;
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    VkFramebuffer handle() const { return framebuffer_; }

private:
    void release() noexcept;

    const Context* context_ = nullptr;
    VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
};

} // namespace lf::gpu
