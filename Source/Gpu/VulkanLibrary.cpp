#include "Gpu/VulkanLibrary.hpp"

#include "Core/Error.hpp"

#include <dlfcn.h>
#include <utility>

namespace lf::gpu {

VulkanLibrary::VulkanLibrary() {
    // libvulkan.so.1 is the runtime soname; plain libvulkan.so only exists with the -dev package.
    for (const char* name : {"libvulkan.so.1", "libvulkan.so"}) {
        handle_ = dlopen(name, RTLD_NOW | RTLD_LOCAL);
        if (handle_)
            break;
    }
    if (!handle_)
        fail(Errc::Unsupported,
             "no Vulkan loader found (libvulkan.so.1); install libvulkan1, and mesa-vulkan-drivers for the "
             "CPU "
             "device (lavapipe)");
    getInstanceProcAddr_ =
        reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(handle_, "vkGetInstanceProcAddr"));
    if (!getInstanceProcAddr_) {
        dlclose(handle_);
        handle_ = nullptr;
        fail(Errc::Unsupported, "the Vulkan loader libvulkan.so.1 does not export vkGetInstanceProcAddr");
    }
}

VulkanLibrary::~VulkanLibrary() {
    if (handle_)
        dlclose(handle_);
}

VulkanLibrary::VulkanLibrary(VulkanLibrary&& other) noexcept
    : handle_(std::exchange(other.handle_, nullptr)),
      getInstanceProcAddr_(std::exchange(other.getInstanceProcAddr_, nullptr)) {}

VulkanLibrary& VulkanLibrary::operator=(VulkanLibrary&& other) noexcept {
    if (this != &other) {
        if (handle_)
            dlclose(handle_);
        handle_ = std::exchange(other.handle_, nullptr);
        getInstanceProcAddr_ = std::exchange(other.getInstanceProcAddr_, nullptr);
    }
    return *this;
}

} // namespace lf::gpu
