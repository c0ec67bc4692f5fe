#pragma once
// The images one rasterised frame writes: colour (RGBA8), world position + view depth (RGBA32F: the
// "positions as colours" render the capture's distance estimate reads, and exact depth maps), and a
// D32 depth buffer, plus the framebuffer that binds them to the rasteriser's render pass.
// After SceneRasteriser::record the colour and position images are in COLOR_ATTACHMENT_OPTIMAL and the
// depth image in DEPTH_STENCIL_ATTACHMENT_OPTIMAL: a pass drawn after the opaque geometry (a light field
// node) can load and depth-test against them.
#include "Gpu/Image.hpp"
#include "Gpu/VulkanFunctions.hpp"

#include <cstdint>

namespace lf::scene {

inline constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_UNORM;
inline constexpr VkFormat kPositionFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// A depth attachment (the Gpu module's Image is colour only).
class DepthImage {
public:
    DepthImage() = default;
    DepthImage(const gpu::Context& context, std::uint32_t width, std::uint32_t height);
    ~DepthImage();
    DepthImage(DepthImage&& other) noexcept;
    DepthImage& operator=(DepthImage&& other) noexcept;
    DepthImage(const DepthImage&) = delete;
    DepthImage& operator=(const DepthImage&) = delete;

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }

private:
    void release() noexcept;
    const gpu::Context* context_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
};

class RenderTarget {
public:
    RenderTarget(const gpu::Context& context, VkRenderPass renderPass, std::uint32_t width,
                 std::uint32_t height);
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }
    gpu::Image& colour() { return colour_; }
    gpu::Image& position() { return position_; }
    DepthImage& depth() { return depth_; }
    VkFramebuffer framebuffer() const { return framebuffer_; }

private:
    const gpu::Context* context_;
    std::uint32_t width_;
    std::uint32_t height_;
    gpu::Image colour_;
    gpu::Image position_;
    DepthImage depth_;
    VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
};

} // namespace lf::scene
