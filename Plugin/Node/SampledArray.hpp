#pragma once
// The node's read-only 2D array images (views, cell focus maps): sampled by its shaders, filled by copies.
#include "Gpu/Image.hpp"

#include <string>

namespace lf::node {

inline gpu::ImageDesc sampledArrayDesc(int width, int height, int layers, VkFormat format,
                                       const std::string& name) {
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(width);
    desc.height = std::uint32_t(height);
    desc.layers = std::uint32_t(layers);
    desc.format = format;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.arrayView = true;
    desc.name = name;
    return desc;
}

inline gpu::Image makeSampledArray(const gpu::Context& context, int width, int height, int layers,
                                   VkFormat format, const std::string& name) {
    return gpu::Image(context, sampledArrayDesc(width, height, layers, format, name));
}

} // namespace lf::node
