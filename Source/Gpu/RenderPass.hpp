#pragma once
// A render pass of one subpass: any number of colour attachments and an optional depth attachment, each
// either kept (loaded, drawn over and stored, in the same layout before and after: a node drawing into a
// host's targets leaves them in the layout it found them in) or cleared (contents before the pass discarded).
// And a framebuffer over image views of such targets.
#include "Gpu/VulkanFunctions.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace lf::gpu {

class Context;

// One attachment. `layout` is the one the subpass uses and leaves the image in; `initialLayout` the one it
// is in before the pass (UNDEFINED only with a clear: the old contents are not needed).
struct AttachmentDesc {
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_LOAD;
    VkImageLayout initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;

    // Loaded, drawn over and stored; in `layout` before and after.
    static AttachmentDesc kept(VkFormat format, VkImageLayout layout) {
        return {format, VK_ATTACHMENT_LOAD_OP_LOAD, layout, layout};
    }
    // Cleared to the value begin() is given, stored, left in `layout`.
    static AttachmentDesc cleared(VkFormat format, VkImageLayout layout) {
        return {format, VK_ATTACHMENT_LOAD_OP_CLEAR, VK_IMAGE_LAYOUT_UNDEFINED, layout};
    }
};

struct RenderPassDesc {
    std::vector<AttachmentDesc> colours;
    std::optional<AttachmentDesc> depth; // after the colours in the framebuffer and the clear values
    // true: the pass waits for every earlier command and its attachment writes are visible to every later
    // one (a self-contained pass in a hostless submission). false: whoever records around it (the host's
    // barriers on the targets it declared) orders it.
    bool externalDependencies = false;
    std::string name;

    // One colour and one depth attachment, both kept in their attachment layouts: a pass that draws over a
    // host's targets (the node's composite, the hostless runner's occluders).
    static RenderPassDesc drawOver(VkFormat colourFormat, VkFormat depthFormat, std::string name) {
        return {{AttachmentDesc::kept(colourFormat, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL)},
                AttachmentDesc::kept(depthFormat, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL),
                false,
                std::move(name)};
    }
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
    std::uint32_t colourCount() const { return colourCount_; }
    bool hasDepth() const { return hasDepth_; }
    std::uint32_t attachmentCount() const { return colourCount_ + (hasDepth_ ? 1u : 0u); }
    bool valid() const { return renderPass_ != VK_NULL_HANDLE; }

    // Begins the pass on `framebuffer` over `area` (inline contents). `clears`: one value per attachment, in
    // framebuffer order, when any attachment is cleared; empty otherwise.
    void begin(VkCommandBuffer cmd, VkFramebuffer framebuffer, const VkRect2D& area,
               std::span<const VkClearValue> clears = {}) const;
    void end(VkCommandBuffer cmd) const;

private:
    void release() noexcept;

    const Context* context_ = nullptr;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    std::uint32_t colourCount_ = 0;
    bool hasDepth_ = false;
    bool clears_ = false;
    std::string name_;
};

class Framebuffer {
public:
    Framebuffer() = default;
    // `attachments`: the colour views in the pass' order, then the depth view when the pass has one.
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
