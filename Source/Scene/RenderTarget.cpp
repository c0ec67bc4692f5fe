#include "Scene/RenderTarget.hpp"

#include "Core/Error.hpp"
#include "Gpu/Context.hpp"

#include <array>

namespace lf::scene {

RenderTarget::RenderTarget(const gpu::Context& context, const gpu::RenderPass& renderPass,
                           std::uint32_t width, std::uint32_t height)
    : width_(width), height_(height) {
    if (width == 0 || height == 0 || width > 16384 || height > 16384)
        fail(Errc::InvalidArgument, "render target size ", width, "x", height, " is not in 1..16384");
    if (!context.formatSupports(kDepthFormat, VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
        fail(Errc::Unsupported, "the depth format D32_SFLOAT is not a depth attachment on ",
             context.deviceName());
    colour_ = gpu::Image(context, {width, height, 1, kColourFormat,
                                   VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                       VK_IMAGE_USAGE_SAMPLED_BIT,
                                   false, "lf::scene colour"});
    position_ = gpu::Image(context, {width, height, 1, kPositionFormat,
                                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                     false, "lf::scene position"});
    // TRANSFER_SRC: a host copies tiles of depth into a quilt (Samples/SceneHost/QuiltFrames).
    VkImageUsageFlags depthUsage =
        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if (context.formatSupports(kDepthFormat, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
        depthUsage |= VK_IMAGE_USAGE_SAMPLED_BIT; // a later pass may read the scene's depth
    depth_ = gpu::Image(context, {width, height, 1, kDepthFormat, depthUsage, false, "lf::scene depth"});
    const std::array<VkImageView, 3> views{colour_.view(), position_.view(), depth_.view()};
    framebuffer_ = gpu::Framebuffer(context, renderPass, views, width, height);
}

} // namespace lf::scene
