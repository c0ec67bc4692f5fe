#include "Gpu/Barriers.hpp"

namespace lf::gpu {

void imageBarrier(const DeviceFunctions& vk, VkCommandBuffer cmd, const ImageBarrier& barrier) {
    VkImageMemoryBarrier info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
    info.srcAccessMask = barrier.srcAccess;
    info.dstAccessMask = barrier.dstAccess;
    info.oldLayout = barrier.oldLayout;
    info.newLayout = barrier.newLayout;
    info.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    info.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    info.image = barrier.image;
    info.subresourceRange = barrier.range;
    vk.vkCmdPipelineBarrier(cmd, barrier.srcStage, barrier.dstStage, 0, 0, nullptr, 0, nullptr, 1, &info);
}

void bufferBarrier(const DeviceFunctions& vk, VkCommandBuffer cmd, VkBuffer buffer,
                   VkPipelineStageFlags srcStage, VkAccessFlags srcAccess, VkPipelineStageFlags dstStage,
                   VkAccessFlags dstAccess, VkDeviceSize offset, VkDeviceSize size) {
    VkBufferMemoryBarrier info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
    info.srcAccessMask = srcAccess;
    info.dstAccessMask = dstAccess;
    info.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    info.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    info.buffer = buffer;
    info.offset = offset;
    info.size = size;
    vk.vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 1, &info, 0, nullptr);
}

void memoryBarrier(const DeviceFunctions& vk, VkCommandBuffer cmd, VkPipelineStageFlags srcStage,
                   VkAccessFlags srcAccess, VkPipelineStageFlags dstStage, VkAccessFlags dstAccess) {
    VkMemoryBarrier info{};
    info.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER;
    info.srcAccessMask = srcAccess;
    info.dstAccessMask = dstAccess;
    vk.vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 1, &info, 0, nullptr, 0, nullptr);
}

bool hasWriteAccess(VkAccessFlags access) {
    constexpr VkAccessFlags writes = VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                                     VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                     VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_HOST_WRITE_BIT |
                                     VK_ACCESS_MEMORY_WRITE_BIT;
    return (access & writes) != 0;
}

} // namespace lf::gpu
