#pragma once
// A 2D (optionally layered) VkImage with its own memory and one view: VK_IMAGE_VIEW_TYPE_2D for a single
// layer, 2D_ARRAY for several (or when asked, so a 1-view grid still binds as an array). One mip level, or a
// chain of them: the view then shows every level (for textureLod), and each level has a view of its own (for
// a storage write or a read of that level alone).
// The image remembers its current layout and last use (ImageState) so hostless helpers and the node's own
// resources can transition it without the caller repeating what happened before.
#include "Gpu/Memory.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace lf::gpu {

class Context;

struct ImageDesc {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t layers = 1;
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    bool arrayView = false;      // force VK_IMAGE_VIEW_TYPE_2D_ARRAY even for one layer
    std::string name;            // debug name (VK_EXT_debug_utils)
    std::uint32_t mipLevels = 1; // level l is max(1, size >> l), as Vulkan sizes them
};

// The layout the image is in and the stages/accesses of its latest use (the source scope of the next
// barrier).
struct ImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags stage = VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT;
    VkAccessFlags access = 0;
};

class Image {
public:
    Image() = default;
    // Throws lf::Error when the format does not support the usage on this device.
    Image(const Context& context, const ImageDesc& desc);
    ~Image();
    Image(Image&& other) noexcept;
    Image& operator=(Image&& other) noexcept;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkImageViewType viewType() const { return viewType_; }
    VkFormat format() const { return format_; }
    VkImageUsageFlags usage() const { return usage_; }
    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }
    std::uint32_t layers() const { return layers_; }
    std::uint32_t mipLevels() const { return mipLevels_; }
    std::uint32_t width(std::uint32_t level) const { return std::max(width_ >> level, 1u); }
    std::uint32_t height(std::uint32_t level) const { return std::max(height_ >> level, 1u); }
    // Mip level `level` alone, all layers (view() itself for a single-level image).
    VkImageView levelView(std::uint32_t level) const {
        return levelViews_.empty() ? view_ : levelViews_.at(level);
    }
    bool valid() const { return image_ != VK_NULL_HANDLE; }
    const Context& context() const { return *context_; }

    const ImageState& state() const { return state_; }
    // Records a barrier (all layers) from the tracked state to `layout`, for use by (stage, access), and
    // makes that the tracked state. Read-after-read in the same layout records nothing.
    void transition(VkCommandBuffer cmd, VkImageLayout layout, VkPipelineStageFlags stage,
                    VkAccessFlags access);
    // Declares a state reached outside transition() (e.g. by a host barrier or a render pass).
    void assumeState(const ImageState& state) { state_ = state; }

    VkDescriptorImageInfo descriptor(VkImageLayout layout, VkSampler sampler = VK_NULL_HANDLE) const {
        return {sampler, view_, layout};
    }

private:
    void release() noexcept;

    const Context* context_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    VkImageViewType viewType_ = VK_IMAGE_VIEW_TYPE_2D;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkImageUsageFlags usage_ = 0;
    std::uint32_t width_ = 0;
    std::uint32_t height_ = 0;
    std::uint32_t layers_ = 0;
    std::uint32_t mipLevels_ = 1;
    std::vector<VkImageView> levelViews_; // one per level when there are several
    ImageState state_;
};

// The aspects of a format: depth and/or stencil for depth formats, colour otherwise.
VkImageAspectFlags aspectOf(VkFormat format);

// Bytes per texel of the uncompressed colour formats the module uses; 0 for others.
std::uint32_t texelSize(VkFormat format);

} // namespace lf::gpu
