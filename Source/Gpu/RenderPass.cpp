#include "Gpu/RenderPass.hpp"

#include "Core/Assert.hpp"
#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <utility>
#include <vector>

namespace lf::gpu {

namespace {

VkAttachmentDescription attachmentDescription(const AttachmentDesc& desc) {
    const bool cleared = desc.load == VK_ATTACHMENT_LOAD_OP_CLEAR;
    VkAttachmentDescription attachment{};
    attachment.format = desc.format;
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = desc.load;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = cleared ? VK_ATTACHMENT_LOAD_OP_DONT_CARE : VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.stencilStoreOp = cleared ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    attachment.initialLayout = desc.initialLayout;
    attachment.finalLayout = desc.layout;
    return attachment;
}

constexpr VkPipelineStageFlags kAttachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                   VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                   VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags kAttachmentWrites =
    VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags kAnyMemoryAccess = VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT;

} // namespace

RenderPass::RenderPass(const Context& context, const RenderPassDesc& desc)
    : context_(&context), colourCount_(static_cast<std::uint32_t>(desc.colours.size())),
      hasDepth_(desc.depth.has_value()), name_(desc.name) {
    std::vector<VkAttachmentDescription> attachments;
    std::vector<VkAttachmentReference> colourRefs;
    for (const AttachmentDesc& colour : desc.colours) {
        colourRefs.push_back({static_cast<std::uint32_t>(attachments.size()), colour.layout});
        attachments.push_back(attachmentDescription(colour));
    }
    VkAttachmentReference depthRef{};
    if (desc.depth) {
        depthRef = {static_cast<std::uint32_t>(attachments.size()), desc.depth->layout};
        attachments.push_back(attachmentDescription(*desc.depth));
    }
    for (const VkAttachmentDescription& attachment : attachments)
        clears_ = clears_ || attachment.loadOp == VK_ATTACHMENT_LOAD_OP_CLEAR;
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = colourCount_;
    subpass.pColorAttachments = colourRefs.data();
    subpass.pDepthStencilAttachment = hasDepth_ ? &depthRef : nullptr;
    // Before: whatever read or wrote the targets last (a readback, a later pass of the previous frame).
    // After: a later pass or a transfer reads or writes the attachments.
    const VkSubpassDependency dependencies[] = {
        {VK_SUBPASS_EXTERNAL, 0, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, kAttachmentStages, kAnyMemoryAccess,
         kAttachmentWrites | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT, 0},
        {0, VK_SUBPASS_EXTERNAL, kAttachmentStages, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, kAttachmentWrites,
         kAnyMemoryAccess, 0},
    };

    VkRenderPassCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    info.attachmentCount = static_cast<std::uint32_t>(attachments.size());
    info.pAttachments = attachments.data();
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = desc.externalDependencies ? 2 : 0;
    info.pDependencies = desc.externalDependencies ? dependencies : nullptr;
    check(context.vk().vkCreateRenderPass(context.device(), &info, nullptr, &renderPass_),
          concat("vkCreateRenderPass (", desc.name, ")"));
    context.setDebugName(VK_OBJECT_TYPE_RENDER_PASS, renderPass_, desc.name);
}

void RenderPass::begin(VkCommandBuffer cmd, VkFramebuffer framebuffer, const VkRect2D& area,
                       std::span<const VkClearValue> clears) const {
    LF_ASSERT(clears_ ? clears.size() == attachmentCount() : clears.empty(), "RenderPass '", name_,
              "': ", clears.size(), " clear values for ", attachmentCount(), " attachments",
              clears_ ? " (some are cleared)" : " (none is cleared)");
    VkRenderPassBeginInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    info.renderPass = renderPass_;
    info.framebuffer = framebuffer;
    info.renderArea = area;
    info.clearValueCount = static_cast<std::uint32_t>(clears.size());
    info.pClearValues = clears.data();
    context_->vk().vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
}

void RenderPass::end(VkCommandBuffer cmd) const {
    context_->vk().vkCmdEndRenderPass(cmd);
}

RenderPass::~RenderPass() {
    release();
}

RenderPass::RenderPass(RenderPass&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      renderPass_(std::exchange(other.renderPass_, VK_NULL_HANDLE)), colourCount_(other.colourCount_),
      hasDepth_(other.hasDepth_), clears_(other.clears_), name_(std::move(other.name_)) {}

RenderPass& RenderPass::operator=(RenderPass&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        renderPass_ = std::exchange(other.renderPass_, VK_NULL_HANDLE);
        colourCount_ = other.colourCount_;
        hasDepth_ = other.hasDepth_;
        clears_ = other.clears_;
        name_ = std::move(other.name_);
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
    const std::size_t expected = pass.attachmentCount();
    LF_ASSERT(attachments.size() == expected, "Framebuffer: the render pass has ", expected,
              " attachments, got ", attachments.size(), " views");
    for (VkImageView view : attachments)
        if (view == VK_NULL_HANDLE)
            fail(Errc::InvalidArgument, "Framebuffer: an attachment image view is null");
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
