// Hostless submission: one reusable command buffer and fence per Context. Tools and tests record, submit and
// wait; the render node itself never submits (it records into the host's command buffer).
#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <limits>

namespace lf::gpu {

void Context::createSubmitObjects() {
    VkCommandPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily_;
    check(deviceFunctions_.vkCreateCommandPool(device_, &poolInfo, nullptr, &commandPool_),
          "vkCreateCommandPool");
    setDebugName(VK_OBJECT_TYPE_COMMAND_POOL, commandPool_, "lf::gpu::Context submit pool");

    VkCommandBufferAllocateInfo allocateInfo{};
    allocateInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    allocateInfo.commandPool = commandPool_;
    allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocateInfo.commandBufferCount = 1;
    check(deviceFunctions_.vkAllocateCommandBuffers(device_, &allocateInfo, &commandBuffer_),
          "vkAllocateCommandBuffers");

    VkFenceCreateInfo fenceInfo{};
    fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    check(deviceFunctions_.vkCreateFence(device_, &fenceInfo, nullptr, &fence_), "vkCreateFence");
}

std::uint64_t Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
    const std::lock_guard lock(submitMutex_);
    VkCommandBufferBeginInfo beginInfo{};
    beginInfo.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    beginInfo.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(deviceFunctions_.vkBeginCommandBuffer(commandBuffer_, &beginInfo), "vkBeginCommandBuffer");
    try {
        record(commandBuffer_);
    } catch (...) {
        // Leave the buffer executable-but-unsubmitted so the next begin (implicit reset) is valid.
        deviceFunctions_.vkEndCommandBuffer(commandBuffer_);
        throw;
    }
    check(deviceFunctions_.vkEndCommandBuffer(commandBuffer_), "vkEndCommandBuffer");

    VkSubmitInfo submitInfo{};
    submitInfo.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submitInfo.commandBufferCount = 1;
    submitInfo.pCommandBuffers = &commandBuffer_;
    check(deviceFunctions_.vkQueueSubmit(queue_, 1, &submitInfo, fence_), "vkQueueSubmit");
    check(deviceFunctions_.vkWaitForFences(device_, 1, &fence_, VK_TRUE,
                                           std::numeric_limits<std::uint64_t>::max()),
          "vkWaitForFences");
    check(deviceFunctions_.vkResetFences(device_, 1, &fence_), "vkResetFences");
    return ++submissions_;
}

} // namespace lf::gpu
