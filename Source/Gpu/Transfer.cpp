#include "Gpu/Transfer.hpp"

#include "Core/Error.hpp"
#include "Gpu/Barriers.hpp"
#include "Gpu/Context.hpp"

#include <glm/gtc/packing.hpp>

#include <cstring>

namespace lf::gpu {

namespace {

bool isRGBA8(VkFormat format) {
    return format == VK_FORMAT_R8G8B8A8_UNORM || format == VK_FORMAT_R8G8B8A8_SRGB;
}
bool isBGRA8(VkFormat format) {
    return format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
}

void checkLayer(const Image& image, std::uint32_t layer, const char* what) {
    if (layer >= image.layers())
        fail(Errc::InvalidArgument, what, ": layer ", layer, " of an image with ", image.layers(), " layers");
}

VkBufferImageCopy layerCopy(const Image& image, std::uint32_t layer, VkDeviceSize bufferOffset,
                            std::uint32_t level = 0) {
    VkBufferImageCopy region{};
    region.bufferOffset = bufferOffset;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, layer, 1};
    region.imageExtent = {image.width(level), image.height(level), 1};
    return region;
}

// Copies the view into staging memory in the image's channel order.
void stagePixels(std::span<std::byte> destination, const Image& image, const ImageRGBA8& pixels) {
    std::memcpy(destination.data(), pixels.rgba.data(), pixels.rgba.size());
    if (isBGRA8(image.format()))
        for (std::size_t i = 0; i < pixels.rgba.size(); i += 4)
            std::swap(destination[i], destination[i + 2]);
}

void checkUpload(const Image& image, std::uint32_t layer, const ImageRGBA8& pixels) {
    checkLayer(image, layer, "upload");
    if (!isRGBA8(image.format()) && !isBGRA8(image.format()))
        fail(Errc::InvalidArgument, "upload of an RGBA8 view into an image of format ",
             static_cast<int>(image.format()), ": only 8-bit RGBA/BGRA images take RGBA8 views");
    if (pixels.width != static_cast<int>(image.width()) ||
        pixels.height != static_cast<int>(image.height()) ||
        pixels.rgba.size() != std::size_t(pixels.width) * std::size_t(pixels.height) * 4)
        fail(Errc::InvalidArgument, "upload of a ", pixels.width, "x", pixels.height, " view into a ",
             image.width(), "x", image.height(), " image");
}

// Copies one layer of one mip level into a new readback buffer and returns it once the GPU finished.
Buffer readLayer(Context& context, Image& image, std::uint32_t layer, std::uint32_t level) {
    checkLayer(image, layer, "readback");
    if (level >= image.mipLevels())
        fail(Errc::InvalidArgument, "readback: mip level ", level, " of an image with ", image.mipLevels(),
             " levels");
    const std::uint32_t bytesPerTexel = texelSize(image.format());
    if (bytesPerTexel == 0)
        fail(Errc::InvalidArgument, "readback: unsupported image format ", static_cast<int>(image.format()));
    if ((image.usage() & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) == 0)
        fail(Errc::InvalidArgument,
             "readback: the image was not created with VK_IMAGE_USAGE_TRANSFER_SRC_BIT");
    const VkDeviceSize size = VkDeviceSize(image.width(level)) * image.height(level) * bytesPerTexel;
    Buffer readback(context,
                    {size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Readback, "lf::gpu readback"});
    const ImageState before = image.state();
    context.submitAndWait([&](VkCommandBuffer cmd) {
        image.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_ACCESS_TRANSFER_READ_BIT);
        const VkBufferImageCopy region = layerCopy(image, layer, 0, level);
        context.vk().vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                            readback.handle(), 1, &region);
        bufferBarrier(context.vk(), cmd, readback.handle(), VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
        // Reading back must not change how the caller left the image.
        if (before.layout != VK_IMAGE_LAYOUT_UNDEFINED &&
            before.layout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL)
            image.transition(cmd, before.layout, before.stage, before.access);
    });
    return readback;
}

} // namespace

void recordImageUpload(VkCommandBuffer cmd, VkBuffer staging, VkDeviceSize stagingOffset, Image& image,
                       std::uint32_t layer) {
    checkLayer(image, layer, "recordImageUpload");
    image.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                     VK_ACCESS_TRANSFER_WRITE_BIT);
    const VkBufferImageCopy region = layerCopy(image, layer, stagingOffset);
    image.context().vk().vkCmdCopyBufferToImage(cmd, staging, image.handle(),
                                                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
}

void recordUploadRGBA8(VkCommandBuffer cmd, UploadRing& ring, Image& image, std::uint32_t layer,
                       const ImageRGBA8& pixels) {
    checkUpload(image, layer, pixels);
    const UploadAllocation staging = ring.allocate(pixels.rgba.size(), 16);
    stagePixels(staging.data, image, pixels);
    recordImageUpload(cmd, staging.buffer, staging.offset, image, layer);
}

void uploadImage(Context& context, UploadRing& ring, Image& image, std::uint32_t layer,
                 const ImageRGBA8& pixels, VkImageLayout finalLayout, VkPipelineStageFlags finalStage,
                 VkAccessFlags finalAccess) {
    checkUpload(image, layer, pixels);
    const VkDeviceSize size = pixels.rgba.size();
    if (size > ring.capacity()) {
        Buffer temporary(context, {size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::Upload,
                                   "lf::gpu temporary staging"});
        stagePixels(temporary.bytes(), image, pixels);
        context.submitAndWait([&](VkCommandBuffer cmd) {
            recordImageUpload(cmd, temporary.handle(), 0, image, layer);
            image.transition(cmd, finalLayout, finalStage, finalAccess);
        });
        return;
    }
    const std::uint64_t submission = context.submitAndWait([&](VkCommandBuffer cmd) {
        recordUploadRGBA8(cmd, ring, image, layer, pixels);
        image.transition(cmd, finalLayout, finalStage, finalAccess);
    });
    ring.endFrame(submission);
    ring.release(submission);
}

ImageRGBA8 readbackRGBA8(Context& context, Image& image, std::uint32_t layer, std::uint32_t level) {
    if (!isRGBA8(image.format()) && !isBGRA8(image.format()))
        fail(Errc::InvalidArgument, "readbackRGBA8: image format ", static_cast<int>(image.format()),
             " is not 8-bit RGBA/BGRA (use readbackFloat)");
    const Buffer readback = readLayer(context, image, layer, level);
    ImageRGBA8 result(static_cast<int>(image.width(level)), static_cast<int>(image.height(level)));
    std::memcpy(result.rgba.data(), readback.mapped(), result.rgba.size());
    if (isBGRA8(image.format()))
        for (std::size_t i = 0; i < result.rgba.size(); i += 4)
            std::swap(result.rgba[i], result.rgba[i + 2]);
    return result;
}

ImageF readbackFloat(Context& context, Image& image, std::uint32_t layer, std::uint32_t level) {
    int channels = 0;
    switch (image.format()) {
    case VK_FORMAT_R32_SFLOAT:
        channels = 1;
        break;
    case VK_FORMAT_R32G32_SFLOAT:
        channels = 2;
        break;
    case VK_FORMAT_R32G32B32A32_SFLOAT:
        channels = 4;
        break;
    case VK_FORMAT_R16G16B16A16_SFLOAT: {
        const Buffer readback = readLayer(context, image, layer, level);
        ImageF result(static_cast<int>(image.width(level)), static_cast<int>(image.height(level)), 4);
        const auto* halves = reinterpret_cast<const std::uint16_t*>(readback.mapped());
        for (std::size_t i = 0; i < result.data.size(); ++i)
            result.data[i] = glm::unpackHalf1x16(halves[i]);
        return result;
    }
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
        return toFloat(readbackRGBA8(context, image, layer, level));
    default:
        fail(Errc::InvalidArgument, "readbackFloat: unsupported image format ",
             static_cast<int>(image.format()),
             " (R32, R32G32, R32G32B32A32 float, R16G16B16A16 float or 8-bit RGBA)");
    }
    const Buffer readback = readLayer(context, image, layer, level);
    ImageF result(static_cast<int>(image.width(level)), static_cast<int>(image.height(level)), channels);
    std::memcpy(result.data.data(), readback.mapped(), result.data.size() * sizeof(float));
    return result;
}

void uploadBuffer(Context& context, UploadRing& ring, Buffer& destination, std::span<const std::byte> bytes,
                  VkDeviceSize offset) {
    if (bytes.empty())
        return;
    if (offset > destination.size() || bytes.size() > destination.size() - offset)
        fail(Errc::InvalidArgument, "uploadBuffer: ", bytes.size(), " bytes at offset ", offset,
             " exceed the buffer's ", destination.size(), " bytes");
    Buffer temporary;
    VkBuffer source = VK_NULL_HANDLE;
    VkDeviceSize sourceOffset = 0;
    if (bytes.size() > ring.capacity()) {
        temporary = Buffer(context, {bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::Upload,
                                     "lf::gpu temporary staging"});
        temporary.write(bytes);
        source = temporary.handle();
    } else {
        const UploadAllocation staging = ring.upload(bytes);
        source = staging.buffer;
        sourceOffset = staging.offset;
    }
    const std::uint64_t submission = context.submitAndWait([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{sourceOffset, offset, bytes.size()};
        context.vk().vkCmdCopyBuffer(cmd, source, destination.handle(), 1, &region);
        bufferBarrier(context.vk(), cmd, destination.handle(), VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                      VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT, offset, bytes.size());
    });
    ring.endFrame(submission);
    ring.release(submission);
}

std::vector<std::byte> readbackBuffer(Context& context, const Buffer& source, VkDeviceSize offset,
                                      VkDeviceSize size) {
    if (offset > source.size())
        fail(Errc::InvalidArgument, "readbackBuffer: offset ", offset, " beyond the buffer's ", source.size(),
             " bytes");
    if (size == VK_WHOLE_SIZE)
        size = source.size() - offset;
    if (size > source.size() - offset)
        fail(Errc::InvalidArgument, "readbackBuffer: ", size, " bytes at offset ", offset,
             " exceed the buffer's ", source.size(), " bytes");
    std::vector<std::byte> bytes(static_cast<std::size_t>(size));
    if (size == 0)
        return bytes;
    Buffer readback(context,
                    {size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Readback, "lf::gpu readback"});
    context.submitAndWait([&](VkCommandBuffer cmd) {
        // Earlier hostless submissions completed, but their writes must still be made available to the copy.
        memoryBarrier(context.vk(), cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_ACCESS_MEMORY_WRITE_BIT,
                      VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
        const VkBufferCopy region{offset, 0, size};
        context.vk().vkCmdCopyBuffer(cmd, source.handle(), readback.handle(), 1, &region);
        bufferBarrier(context.vk(), cmd, readback.handle(), VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
    });
    readback.read(bytes);
    return bytes;
}

} // namespace lf::gpu
