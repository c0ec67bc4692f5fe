#pragma once
// Pipeline barriers with classic vkCmdPipelineBarrier (not synchronization2), so hosts need no extra feature.
#include "Gpu/VulkanFunctions.hpp"

namespace lf::gpu {

struct ImageBarrier {
    VkImage image = VK_NULL_HANDLE;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED; // UNDEFINED discards the contents
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_GENERAL;
    VkPipelineStageFlags srcStage = VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT;
    VkAccessFlags srcAccess = 0;
    VkPipelineStageFlags dstStage = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT;
    VkAccessFlags dstAccess = 0;
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, VK_REMAINING_MIP_LEVELS, 0,
                                  VK_REMAINING_ARRAY_LAYERS};
};

void imageBarrier(const DeviceFunctions& vk, VkCommandBuffer cmd, const ImageBarrier& barrier);

// Makes [offset, offset + size) written under (srcStage, srcAccess) visible to (dstStage, dstAccess).
void bufferBarrier(const DeviceFunctions& vk, VkCommandBuffer cmd, VkBuffer buffer,
                   VkPipelineStageFlags srcStage, VkAccessFlags srcAccess, VkPipelineStageFlags dstStage,
                   VkAccessFlags dstAccess, VkDeviceSize offset = 0, VkDeviceSize size = VK_WHOLE_SIZE);

// A global memory barrier, e.g. between two compute passes that share many buffers.
void memoryBarrier(const DeviceFunctions& vk, VkCommandBuffer cmd, VkPipelineStageFlags srcStage,
                   VkAccessFlags srcAccess, VkPipelineStageFlags dstStage, VkAccessFlags dstAccess);

// Whether `access` contains a write (a read after it needs a barrier; a read after a read does not).
bool hasWriteAccess(VkAccessFlags access);

} // namespace lf::gpu
