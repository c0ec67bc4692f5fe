#pragma once
// The images one rasterised frame writes: colour (RGBA8), world position + view depth (RGBA32F: the
// "positions as colours" render the capture's distance estimate reads, and exact depth maps), and a
// D32 depth buffer, plus the framebuffer that binds them to the rasteriser's render pass.
// After SceneRasteriser::record the colour and position images are in COLOR_ATTACHMENT_OPTIMAL and the
// depth image in DEPTH_STENCIL_ATTACHMENT_OPTIMAL: a pass drawn after the opaque geometry (a light field
// node) can load and depth-test against them.
#include "Gpu/Image.hpp"
#include "Gpu/RenderPass.hpp"

#include <cstdint>

namespace lf::scene {

inline constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_UNORM;
inline constexpr VkFormat kPositionFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

class RenderTarget {
public:
    // Throws lf::Error for a size outside 1..16384 or a device without a D32 depth attachment.
    RenderTarget(const gpu::Context& context, const gpu::RenderPass& renderPass, std::uint32_t width,
                 std::uint32_t height);
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }
    gpu::Image& colour() { return colour_; }
    gpu::Image& position() { return position_; }
    gpu::Image& depth() { return depth_; }
    VkFramebuffer framebuffer() const { return framebuffer_.handle(); }

private:
    std::uint32_t width_;
    std::uint32_t height_;
    gpu::Image colour_;
    gpu::Image position_;
    gpu::Image depth_;
    gpu::Framebuffer framebuffer_;
};

} // namespace lf::scene
