#include "Scene/RenderTarget.hpp"

#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Memory.hpp"

#include <array>
#include <utility>

namespace lf::scene {

DepthImage::DepthImage(const gpu::Context& context, std::uint32_t width, std::uint32_t height)
    : context_(&context) {
    if (!context.formatSupports(kDepthFormat, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
        fail("the depth format D32_SFLOAT is not a depth attachment on ", context.deviceName());
    const gpu::DeviceFunctions& vk = context.vk();
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = kDepthFormat;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (context.formatSupports(kDepthFormat, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
        info.usage |= VK_IMAGE_USAGE_SAMPLED_BIT; // a later pass may read the scene's depth
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    gpu::check(vk.vkCreateImage(context.device(), &info, nullptr, &image_), "vkCreateImage (depth)");
    VkMemoryRequirements requirements{};
    vk.vkGetImageMemoryRequirements(context.device(), image_, &requirements);
    memory_ = gpu::allocateMemory(context, requirements, gpu::MemoryKind::DeviceLocal);
    gpu::check(vk.vkBindImageMemory(context.device(), image_, memory_, 0), "vkBindImageMemory (depth)");
    VkImageViewCreateInfo viewInfo{};
    viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    viewInfo.image = image_;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = kDepthFormat;
    viewInfo.subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
    gpu::check(vk.vkCreateImageView(context.device(), &viewInfo, nullptr, &view_),
               "vkCreateImageView (depth)");
    context.setDebugName(VK_OBJECT_TYPE_IMAGE, image_, "lf::scene depth");
}

DepthImage::~DepthImage() {
    release();
}

DepthImage::DepthImage(DepthImage&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)), image_(std::exchange(other.image_, VK_NULL_HANDLE)),
      memory_(std::exchange(other.memory_, VK_NULL_HANDLE)),
      view_(std::exchange(other.view_, VK_NULL_HANDLE)) {}

DepthImage& DepthImage::operator=(DepthImage&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    }
    return *this;
}

void DepthImage::release() noexcept {
    if (!context_)
        return;
    const gpu::DeviceFunctions& vk = context_->vk();
    if (view_)
        vk.vkDestroyImageView(context_->device(), view_, nullptr);
    if (image_)
        vk.vkDestroyImage(context_->device(), image_, nullptr);
    if (memory_)
        vk.vkFreeMemory(context_->device(), memory_, nullptr);
    view_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
}

RenderTarget::RenderTarget(const gpu::Context& context, VkRenderPass renderPass, std::uint32_t width,
                           std::uint32_t height)
    : context_(&context), width_(width), height_(height) {
    if (width == 0 || height == 0 || width > 16384 || height > 16384)
        fail("render target size ", width, "x", height, " is not in 1..16384");
    colour_ = gpu::Image(context, {width, height, 1, kColourFormat,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                       VK_IMAGE_USAGE_SAMPLED_BIT,
                                   false, "lf::scene colour"});
    position_ = gpu::Image(context, {width, height, 1, kPositionFormat,
                                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                     false, "lf::scene position"});
    depth_ = DepthImage(context, width, height);
    const std::array<VkImageView, 3> views{colour_.view(), position_.view(), depth_.view()};
    VkFramebufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    info.renderPass = renderPass;
    info.attachmentCount = std::uint32_t(views.size());
    info.pAttachments = views.data();
    info.width = width;
    info.height = height;
    info.layers = 1;
    gpu::check(context.vk().vkCreateFramebuffer(context.device(), &info, nullptr, &framebuffer_),
               "vkCreateFramebuffer");
}

RenderTarget::~RenderTarget() {
    if (framebuffer_)
        context_->vk().vkDestroyFramebuffer(context_->device(), framebuffer_, nullptr);
}

} // namespace lf::scene
