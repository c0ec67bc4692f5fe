#include "Gpu/Image.hpp"

#include "Core/Error.hpp"
#include "Gpu/Barriers.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <utility>

namespace lf::gpu {

namespace {

// The format features each usage needs, so an unsupported combination fails here with a readable message
// instead of as a validation error (or worse) later.
VkFormatFeatureFlags requiredFeatures(VkImageUsageFlags usage) {
    VkFormatFeatureFlags features = 0;
    if (usage & VK_IMAGE_USAGE_SAMPLED_BIT)
        features |= VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
    if (usage & VK_IMAGE_USAGE_STORAGE_BIT)
        features |= VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT;
    if (usage & VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT)
        features |= VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
    if (usage & VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT)
        features |= VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT;
    if (usage & VK_IMAGE_USAGE_TRANSFER_SRC_BIT)
        features |= VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
    if (usage & VK_IMAGE_USAGE_TRANSFER_DST_BIT)
        features |= VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
    return features;
}

} // namespace

VkImageAspectFlags aspectOf(VkFormat format) {
    switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
        return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    default:
        return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

std::uint32_t texelSize(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8_UNORM:
        return 1;
    case VK_FORMAT_R8G8_UNORM:
    case VK_FORMAT_R16_SFLOAT:
        return 2;
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
        return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
        return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
        return 16;
    default:
        return 0;
    }
}

Image::Image(const Context& context, const ImageDesc& desc)
    : context_(&context), format_(desc.format), usage_(desc.usage), width_(desc.width), height_(desc.height),
      layers_(desc.layers), mipLevels_(desc.mipLevels) {
    if (desc.width == 0 || desc.height == 0 || desc.layers == 0)
        fail(Errc::InvalidArgument, "Image '", desc.name, "': size ", desc.width, "x", desc.height, "x",
             desc.layers, " must be non-zero");
    if (desc.mipLevels == 0 || (std::max(desc.width, desc.height) >> (desc.mipLevels - 1)) == 0)
        fail(Errc::InvalidArgument, "Image '", desc.name, "': ", desc.mipLevels, " mip levels for ",
             desc.width, "x", desc.height, " (at least one, at most one per halving)");
    const VkPhysicalDeviceLimits& limits = context.limits();
    if (desc.width > limits.maxImageDimension2D || desc.height > limits.maxImageDimension2D ||
        desc.layers > limits.maxImageArrayLayers)
        fail(Errc::Unsupported, "Image '", desc.name, "': ", desc.width, "x", desc.height, "x", desc.layers,
             " exceeds the device limits (", limits.maxImageDimension2D, " px, ", limits.maxImageArrayLayers,
             " layers)");
    if (!context.formatSupports(desc.format, requiredFeatures(desc.usage)))
        fail(Errc::Unsupported, "Image '", desc.name, "': format ", static_cast<int>(desc.format),
             " does not support usage 0x", std::hex, desc.usage, " on ", context.deviceName());

    const DeviceFunctions& vk = context.vk();
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = desc.layers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    check(vk.vkCreateImage(context.device(), &info, nullptr, &image_), "vkCreateImage");
    try {
        VkMemoryRequirements requirements{};
        vk.vkGetImageMemoryRequirements(context.device(), image_, &requirements);
        memory_ = allocateMemory(context, requirements, MemoryKind::DeviceLocal);
        check(vk.vkBindImageMemory(context.device(), image_, memory_, 0), "vkBindImageMemory");

        viewType_ = desc.layers > 1 || desc.arrayView ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
        VkImageViewCreateInfo viewInfo{};
        viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
        viewInfo.image = image_;
        viewInfo.viewType = viewType_;
        viewInfo.format = desc.format;
        // A depth/stencil image's view shows its depth (what a depth attachment or a sampler reads).
        viewInfo.subresourceRange = {aspectOf(desc.format) & ~VkImageAspectFlags(VK_IMAGE_ASPECT_STENCIL_BIT),
                                     0, desc.mipLevels, 0, desc.layers};
        check(vk.vkCreateImageView(context.device(), &viewInfo, nullptr, &view_), "vkCreateImageView");
        for (std::uint32_t level = 0; desc.mipLevels > 1 && level < desc.mipLevels; ++level) {
            viewInfo.subresourceRange.baseMipLevel = level;
            viewInfo.subresourceRange.levelCount = 1;
            VkImageView levelView = VK_NULL_HANDLE;
            check(vk.vkCreateImageView(context.device(), &viewInfo, nullptr, &levelView),
                  "vkCreateImageView");
            levelViews_.push_back(levelView);
        }
    } catch (...) {
        release();
        throw;
    }
    context.setDebugName(VK_OBJECT_TYPE_IMAGE, image_, desc.name);
    context.setDebugName(VK_OBJECT_TYPE_IMAGE_VIEW, view_, desc.name);
}

Image::~Image() {
    release();
}

Image::Image(Image&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)), image_(std::exchange(other.image_, VK_NULL_HANDLE)),
      memory_(std::exchange(other.memory_, VK_NULL_HANDLE)),
      view_(std::exchange(other.view_, VK_NULL_HANDLE)), viewType_(other.viewType_), format_(other.format_),
      usage_(other.usage_), width_(other.width_), height_(other.height_), layers_(other.layers_),
      mipLevels_(other.mipLevels_), levelViews_(std::exchange(other.levelViews_, {})), state_(other.state_) {}

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        image_ = std::exchange(other.image_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        view_ = std::exchange(other.view_, VK_NULL_HANDLE);
        viewType_ = other.viewType_;
        format_ = other.format_;
        usage_ = other.usage_;
        width_ = other.width_;
        height_ = other.height_;
        layers_ = other.layers_;
        mipLevels_ = other.mipLevels_;
        levelViews_ = std::exchange(other.levelViews_, {});
        state_ = other.state_;
    }
    return *this;
}

void Image::release() noexcept {
    if (!context_)
        return;
    const DeviceFunctions& vk = context_->vk();
    for (VkImageView levelView : levelViews_)
        vk.vkDestroyImageView(context_->device(), levelView, nullptr);
    levelViews_.clear();
    if (view_ != VK_NULL_HANDLE)
        vk.vkDestroyImageView(context_->device(), view_, nullptr);
    if (image_ != VK_NULL_HANDLE)
        vk.vkDestroyImage(context_->device(), image_, nullptr);
    if (memory_ != VK_NULL_HANDLE)
        vk.vkFreeMemory(context_->device(), memory_, nullptr);
    view_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
}

void Image::transition(VkCommandBuffer cmd, VkImageLayout layout, VkPipelineStageFlags stage,
                       VkAccessFlags access) {
    if (layout == state_.layout && !hasWriteAccess(state_.access) && !hasWriteAccess(access)) {
        // Reads after reads need no barrier; a later write must wait for all of them, so accumulate.
        state_.stage |= stage;
        state_.access |= access;
        return;
    }
    ImageBarrier barrier;
    barrier.image = image_;
    barrier.oldLayout = state_.layout;
    barrier.newLayout = layout;
    barrier.srcStage = state_.stage;
    barrier.srcAccess = state_.access;
    barrier.dstStage = stage;
    barrier.dstAccess = access;
    barrier.range.aspectMask = aspectOf(format_);
    imageBarrier(context_->vk(), cmd, barrier);
    state_ = {layout, stage, access};
}

} // namespace lf::gpu
