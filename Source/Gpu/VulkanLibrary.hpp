#pragma once
// The Vulkan loader, opened at run time (dlopen "libvulkan.so.1"). Not linking the loader lets the plugin
// load on machines without Vulkan and report a clear error instead of failing to start.
#include <vulkan/vulkan.h>

namespace lf::gpu {

class VulkanLibrary {
public:
    // Throws lf::Error when no loader is installed.
    VulkanLibrary();
    ~VulkanLibrary();
    VulkanLibrary(VulkanLibrary&& other) noexcept;
    VulkanLibrary& operator=(VulkanLibrary&& other) noexcept;
    VulkanLibrary(const VulkanLibrary&) = delete;
    VulkanLibrary& operator=(const VulkanLibrary&) = delete;

    PFN_vkGetInstanceProcAddr getInstanceProcAddr() const { return getInstanceProcAddr_; }

private:
    void* handle_ = nullptr;
    PFN_vkGetInstanceProcAddr getInstanceProcAddr_ = nullptr;
};

} // namespace lf::gpu
