#pragma once
// Moving pixels and bytes between the CPU and GPU resources.
//   record*:   only record commands (usable inside a host's or a node's command buffer);
//   the rest:  hostless helpers that record, submit through Context::submitAndWait and wait.
// Image transitions cover all layers and use the image's tracked state (Image::state()).
#include "Core/Image.hpp"
#include "Gpu/Buffer.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/UploadRing.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace lf::gpu {

class Context;

// Transitions `image` to TRANSFER_DST and copies the staged texels (tightly packed, width x height) into
// `layer`. The image stays in TRANSFER_DST_OPTIMAL; transition it for its next use.
void recordImageUpload(VkCommandBuffer cmd, VkBuffer staging, VkDeviceSize stagingOffset, Image& image,
                       std::uint32_t layer);

// Stages `pixels` in `ring` (RGBA8 image formats; BGRA formats are swizzled while staging) and records the
// copy into `layer`. Throws lf::Error when the size differs from the image or the ring has no room.
void recordUploadRGBA8(VkCommandBuffer cmd, UploadRing& ring, Image& image, std::uint32_t layer,
                       const ImageRGBA8& pixels);

// Hostless upload of one view into `layer`, leaving the image ready for (finalLayout, finalStage,
// finalAccess). Uses the ring, or a temporary staging buffer when the view is larger than the whole ring.
void uploadImage(Context& context, UploadRing& ring, Image& image, std::uint32_t layer,
                 const ImageRGBA8& pixels,
                 VkImageLayout finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                 VkPipelineStageFlags finalStage = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                 VkAccessFlags finalAccess = VK_ACCESS_SHADER_READ_BIT);

// Hostless readback of one layer of one mip level. The image returns to the layout it was in (TRANSFER_SRC if
// it was UNDEFINED). readbackRGBA8: 8-bit RGBA/BGRA formats. readbackFloat: R32, RG32, RGBA32 float (1, 2, 4
// channels), RGBA16 float and 8-bit RGBA (4 channels scaled to [0, 1]).
ImageRGBA8 readbackRGBA8(Context& context, Image& image, std::uint32_t layer = 0, std::uint32_t level = 0);
ImageF readbackFloat(Context& context, Image& image, std::uint32_t layer = 0, std::uint32_t level = 0);

// Hostless buffer transfers. The destination/source needs TRANSFER_DST/TRANSFER_SRC usage; the copy is made
// visible to all later commands (uploads) or to the host (readbacks).
void uploadBuffer(Context& context, UploadRing& ring, Buffer& destination, std::span<const std::byte> bytes,
                  VkDeviceSize offset = 0);
std::vector<std::byte> readbackBuffer(Context& context, const Buffer& source, VkDeviceSize offset = 0,
                                      VkDeviceSize size = VK_WHOLE_SIZE);

} // namespace lf::gpu
