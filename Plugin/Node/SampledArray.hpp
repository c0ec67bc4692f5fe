#pragma once
// The node's read-only 2D array images (views, cell focus maps, the views' own disparity): sampled by its
// shaders, filled by copies.
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Transfer.hpp"
#include "Gpu/UploadRing.hpp"

#include <cstddef>
#include <span>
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

// Fills layers 0 .. layers − 1 of `image` (texelBytes a texel) in one hostless submission and leaves it
// readable by the compute and fragment shaders. `layerTexels(i)` gives layer i's texels as a contiguous
// container or span (kept only until it is staged), so a caller converting them builds one layer at a time.
template <class LayerTexels>
void uploadLayers(gpu::Context& context, gpu::Image& image, std::size_t layers, std::size_t texelBytes,
                  LayerTexels&& layerTexels) {
    const VkDeviceSize bytes = VkDeviceSize(image.width()) * image.height() * texelBytes;
    gpu::UploadRing ring(context, (bytes + 16) * layers + 256, "lf::node layer staging");
    context.submitAndWait([&](VkCommandBuffer cmd) {
        for (std::size_t i = 0; i < layers; ++i) {
            const auto texels = layerTexels(i);
            const gpu::UploadAllocation staged = ring.upload(std::as_bytes(std::span(texels)));
            gpu::recordImageUpload(cmd, staged.buffer, staged.offset, image, std::uint32_t(i));
        }
        image.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                         VK_ACCESS_SHADER_READ_BIT);
    });
}

} // namespace lf::node
