#include "Node/ColourHistory/ColourHistory.hpp"

#include <utility>

namespace lf::node {

namespace {

gpu::Image makeHistory(const gpu::Context& context, int width, int height) {
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(width);
    desc.height = std::uint32_t(height);
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT; // LF_NODE_HISTORY_FORMAT_GLSL
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.name = "lf::node colour history";
    return gpu::Image(context, desc);
}

} // namespace

void ColourHistory::ensure(const gpu::Context& context, int width, int height, ColourHistory& retired) {
    if (made() && int(images_[0].width()) == width && int(images_[0].height()) == height)
        return;
    if (made())
        retired = std::move(*this);
    *this = ColourHistory{};
    for (gpu::Image& image : images_)
        image = makeHistory(context, width, height);
}

shader::HistoryParams ColourHistory::params(const TemporalSettings& settings, const shader::ProxyRays& rays,
                                            bool blend) const {
    shader::HistoryParams p{};
    p.previousAssetToClip = rays_.assetToClip;
    p.previousViewportOrigin = rays_.viewportOrigin;
    p.previousViewportSize = rays_.viewportSize;
    p.viewportOrigin = rays.viewportOrigin;
    p.currentWeight = settings.historyCurrentWeight;
    p.depthTolerance = settings.historyDepthTolerance;
    p.clampMargin = settings.historyClampMargin;
    p.valid = blend ? 1 : 0;
    return p;
}

void ColourHistory::prepare(VkCommandBuffer cmd) {
    previous().transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                          VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
    gpu::Image& target = current();
    target.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_WRITE_BIT);
    const VkClearColorValue nothing{}; // view depth 0: no point shown there
    const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    target.context().vk().vkCmdClearColorImage(cmd, target.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                               &nothing, 1, &all);
    target.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                      VK_ACCESS_SHADER_WRITE_BIT);
}

void ColourHistory::advance(std::uint64_t frame, const shader::ProxyRays& rays) {
    current_ = 1 - current_;
    rays_ = rays;
    frame_ = frame;
    valid_ = true;
}

std::uint64_t ColourHistory::bytes() const {
    std::uint64_t total = 0;
    for (const gpu::Image& image : images_)
        if (image.valid())
            total += std::uint64_t(image.width()) * image.height() * 8; // RGBA16F
    return total;
}

} // namespace lf::node
