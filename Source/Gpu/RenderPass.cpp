#include "Gpu/RenderPass.hpp"

#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <utility>
#include <vector>

namespace lf::gpu {

namespace {

VkAttachmentDescription loadStoreAttachment(VkFormat format, VkImageLayout layout) {
    VkAttachmentDescription attachment{};
    attachment.format = format;
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.initialLayout = layout;
    attachment.finalLayout = layout;
    return attachment;
}

} // namespace

RenderPass::RenderPass(const Context& context, const RenderPassDesc& desc)
    : context_(&context), hasDepth_(desc.depthFormat != VK_FORMAT_UNDEFINED) {
    std::vector<VkAttachmentDescription> attachments{
        loadStoreAttachment(desc.colourFormat, desc.colourLayout)};
    if (hasDepth_)
        attachments.push_back(loadStoreAttachment(desc.depthFormat, desc.depthLayout));
    const VkAttachmentReference colour{0, desc.colourLayout};
    const VkAttachmentReference depth{1, desc.depthLayout};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colour;
    subpass.pDepthStencilAttachment = hasDepth_ ? &depth : nullptr;

    VkRenderPassCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    info.attachmentCount = static_cast<std::uint32_t>(attachments.size());
    info.pAttachments = attachments.data();
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    check(context.vk().vkCreateRenderPass(context.device(), &info, nullptr, &renderPass_),
          concat("vkCreateRenderPass (", desc.name, ")"));
    context.setDebugName(VK_OBJECT_TYPE_RENDER_PASS, renderPass_, desc.name);
}

RenderPass::~RenderPass() {
    release();
}

RenderPass::RenderPass(RenderPass&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      renderPass_(std::exchange(other.renderPass_, VK_NULL_HANDLE)), hasDepth_(other.hasDepth_) {}

RenderPass& RenderPass::operator=(RenderPass&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        renderPass_ = std::exchange(other.renderPass_, VK_NULL_HANDLE);
        hasDepth_ = other.hasDepth_;
    }
    return *this;
}

void RenderPass::release() noexcept {
    if (context_ && renderPass_ != VK_NULL_HANDLE)
        context_->vk().vkDestroyRenderPass(context_->device(), renderPass_, nullptr);
    renderPass_ = VK_NULL_HANDLE;
}

Framebuffer::Framebuffer(const Context& context, const RenderPass& pass,
                         std::span<const VkImageView> attachments, std::uint32_t width, std::uint32_t height)
    : context_(&context) {
    const std::size_t expected = pass.hasDepth() ? 2 : 1;
    if (attachments.size() != expected)
        fail("Framebuffer: the render pass has ", expected, " attachments, got ", attachments.size(),
             " views");
    for (VkImageView view : attachments)
        if (view == VK_NULL_HANDLE)
            fail("Framebuffer: an attachment image view is null");
    VkFramebufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    info.renderPass = pass.handle();
    info.attachmentCount = static_cast<std::uint32_t>(attachments.size());
    info.pAttachments = attachments.data();
    info.width = width;
    info.height = height;
    info.layers = 1;
    check(context.vk().vkCreateFramebuffer(context.device(), &info, nullptr, &framebuffer_),
          "vkCreateFramebuffer");
}

Framebuffer::~Framebuffer() {
    release();
}

Framebuffer::Framebuffer(Framebuffer&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      framebuffer_(std::exchange(other.framebuffer_, VK_NULL_HANDLE)) {}

Framebuffer& Framebuffer::operator=(Framebuffer&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        framebuffer_ = std::exchange(other.framebuffer_, VK_NULL_HANDLE);
    }
    return *this;
}

void Framebuffer::release() noexcept {
    if (context_ && framebuffer_ != VK_NULL_HANDLE)
        context_->vk().vkDestroyFramebuffer(context_->device(), framebuffer_, nullptr);
    framebuffer_ = VK_NULL_HANDLE;
}

} // namespace lf::gpu
