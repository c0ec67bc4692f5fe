#pragma once
// Vulkan function tables. Nothing is linked against the loader and nothing is global: every Context owns
// its tables, loaded through the vkGetInstanceProcAddr it was given (ours from dlopen, or the host's), so
// contexts on different instances, devices or loaders coexist. The X-macro lists are the single place that
// names the entry points the module uses.
#include <vulkan/vulkan.h>

// Loaded with vkGetInstanceProcAddr(nullptr, ...), before any instance exists.
#define LF_VK_GLOBAL_FUNCTIONS(X)                                                                            \
    X(vkCreateInstance)                                                                                      \
    X(vkEnumerateInstanceExtensionProperties)                                                                \
    X(vkEnumerateInstanceLayerProperties)                                                                    \
    X(vkEnumerateInstanceVersion)

#define LF_VK_INSTANCE_FUNCTIONS(X)                                                                          \
    X(vkDestroyInstance)                                                                                     \
    X(vkEnumeratePhysicalDevices)                                                                            \
    X(vkEnumerateDeviceExtensionProperties)                                                                  \
    X(vkGetPhysicalDeviceProperties)                                                                         \
    X(vkGetPhysicalDeviceProperties2)                                                                        \
    X(vkGetPhysicalDeviceFeatures)                                                                           \
    X(vkGetPhysicalDeviceFeatures2)                                                                          \
    X(vkGetPhysicalDeviceQueueFamilyProperties)                                                              \
    X(vkGetPhysicalDeviceMemoryProperties)                                                                   \
    X(vkGetPhysicalDeviceFormatProperties)                                                                   \
    X(vkCreateDevice)                                                                                        \
    X(vkGetDeviceProcAddr)

// VK_EXT_debug_utils: null unless the instance enabled the extension.
#define LF_VK_INSTANCE_OPTIONAL_FUNCTIONS(X)                                                                 \
    X(vkCreateDebugUtilsMessengerEXT)                                                                        \
    X(vkDestroyDebugUtilsMessengerEXT)                                                                       \
    X(vkSetDebugUtilsObjectNameEXT)                                                                          \
    X(vkCmdBeginDebugUtilsLabelEXT)                                                                          \
    X(vkCmdEndDebugUtilsLabelEXT)

#define LF_VK_DEVICE_FUNCTIONS(X)                                                                            \
    X(vkDestroyDevice)                                                                                       \
    X(vkGetDeviceQueue)                                                                                      \
    X(vkDeviceWaitIdle)                                                                                      \
    X(vkQueueSubmit)                                                                                         \
    X(vkQueueWaitIdle)                                                                                       \
    X(vkAllocateMemory)                                                                                      \
    X(vkFreeMemory)                                                                                          \
    X(vkMapMemory)                                                                                           \
    X(vkUnmapMemory)                                                                                         \
    X(vkCreateBuffer)                                                                                        \
    X(vkDestroyBuffer)                                                                                       \
    X(vkGetBufferMemoryRequirements)                                                                         \
    X(vkBindBufferMemory)                                                                                    \
    X(vkCreateImage)                                                                                         \
    X(vkDestroyImage)                                                                                        \
    X(vkGetImageMemoryRequirements)                                                                          \
    X(vkBindImageMemory)                                                                                     \
    X(vkCreateImageView)                                                                                     \
    X(vkDestroyImageView)                                                                                    \
    X(vkCreateSampler)                                                                                       \
    X(vkDestroySampler)                                                                                      \
    X(vkCreateShaderModule)                                                                                  \
    X(vkDestroyShaderModule)                                                                                 \
    X(vkCreateDescriptorSetLayout)                                                                           \
    X(vkDestroyDescriptorSetLayout)                                                                          \
    X(vkCreatePipelineLayout)                                                                                \
    X(vkDestroyPipelineLayout)                                                                               \
    X(vkCreateComputePipelines)                                                                              \
    X(vkDestroyPipeline)                                                                                     \
    X(vkCreateDescriptorPool)                                                                                \
    X(vkDestroyDescriptorPool)                                                                               \
    X(vkResetDescriptorPool)                                                                                 \
    X(vkAllocateDescriptorSets)                                                                              \
    X(vkUpdateDescriptorSets)                                                                                \
    X(vkCreateCommandPool)                                                                                   \
    X(vkDestroyCommandPool)                                                                                  \
    X(vkAllocateCommandBuffers)                                                                              \
    X(vkFreeCommandBuffers)                                                                                  \
    X(vkBeginCommandBuffer)                                                                                  \
    X(vkEndCommandBuffer)                                                                                    \
    X(vkResetCommandBuffer)                                                                                  \
    X(vkCreateFence)                                                                                         \
    X(vkDestroyFence)                                                                                        \
    X(vkWaitForFences)                                                                                       \
    X(vkResetFences)                                                                                         \
    X(vkCreateQueryPool)                                                                                     \
    X(vkDestroyQueryPool)                                                                                    \
    X(vkGetQueryPoolResults)                                                                                 \
    X(vkCmdResetQueryPool)                                                                                   \
    X(vkCmdWriteTimestamp)                                                                                   \
    X(vkCmdBindPipeline)                                                                                     \
    X(vkCmdBindDescriptorSets)                                                                               \
    X(vkCmdPushConstants)                                                                                    \
    X(vkCmdDispatch)                                                                                         \
    X(vkCmdDispatchIndirect)                                                                                 \
    X(vkCmdPipelineBarrier)                                                                                  \
    X(vkCmdCopyBuffer)                                                                                       \
    X(vkCmdCopyBufferToImage)                                                                                \
    X(vkCmdCopyImage)                                                                                        \
    X(vkCmdCopyImageToBuffer)                                                                                \
    X(vkCmdFillBuffer)                                                                                       \
    X(vkCmdUpdateBuffer)                                                                                     \
    X(vkCmdClearColorImage)                                                                                  \
    X(vkCmdClearDepthStencilImage)                                                                           \
    X(vkCreateRenderPass)                                                                                    \
    X(vkDestroyRenderPass)                                                                                   \
    X(vkCreateFramebuffer)                                                                                   \
    X(vkDestroyFramebuffer)                                                                                  \
    X(vkCreateGraphicsPipelines)                                                                             \
    X(vkCmdBeginRenderPass)                                                                                  \
    X(vkCmdEndRenderPass)                                                                                    \
    X(vkCmdSetViewport)                                                                                      \
    X(vkCmdSetScissor)                                                                                       \
    X(vkCmdClearAttachments)                                                                                 \
    X(vkCmdBindVertexBuffers)                                                                                \
    X(vkCmdBindIndexBuffer)                                                                                  \
    X(vkCmdDraw)                                                                                             \
    X(vkCmdDrawIndexed)

namespace lf::gpu {

#define LF_VK_DECLARE_MEMBER(name) PFN_##name name = nullptr;

struct GlobalFunctions {
    PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr = nullptr;
    LF_VK_GLOBAL_FUNCTIONS(LF_VK_DECLARE_MEMBER)
};

struct InstanceFunctions {
    PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr = nullptr;
    LF_VK_INSTANCE_FUNCTIONS(LF_VK_DECLARE_MEMBER)
    LF_VK_INSTANCE_OPTIONAL_FUNCTIONS(LF_VK_DECLARE_MEMBER)
};

struct DeviceFunctions {
    LF_VK_DEVICE_FUNCTIONS(LF_VK_DECLARE_MEMBER)
};

#undef LF_VK_DECLARE_MEMBER

// Each throws lf::Error naming the first required entry point the loader does not provide.
GlobalFunctions loadGlobalFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr);
InstanceFunctions loadInstanceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance);
DeviceFunctions loadDeviceFunctions(const InstanceFunctions& instanceFunctions, VkDevice device);

} // namespace lf::gpu
