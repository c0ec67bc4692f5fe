#include "Gpu/VulkanFunctions.hpp"

#include "Core/Error.hpp"

namespace lf::gpu {

namespace {

// Vulkan returns PFN_vkVoidFunction; every table member has its own PFN type of the same representation.
template <typename Pfn>
void assign(Pfn& target, PFN_vkVoidFunction function) {
    target = reinterpret_cast<Pfn>(function);
}

} // namespace

GlobalFunctions loadGlobalFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr) {
    if (!getInstanceProcAddr)
        fail(Errc::InvalidArgument, "Vulkan: vkGetInstanceProcAddr is null");
    GlobalFunctions table;
    table.vkGetInstanceProcAddr = getInstanceProcAddr;
#define LF_VK_LOAD(name)                                                                                     \
    assign(table.name, getInstanceProcAddr(nullptr, #name));                                                 \
    if (!table.name)                                                                                         \
        fail(Errc::Unsupported, "Vulkan loader does not provide " #name " (a Vulkan 1.1 loader is "          \
                                "required)");
    LF_VK_GLOBAL_FUNCTIONS(LF_VK_LOAD)
#undef LF_VK_LOAD
    return table;
}

InstanceFunctions loadInstanceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance) {
    if (!getInstanceProcAddr || instance == VK_NULL_HANDLE)
        fail(Errc::InvalidArgument,
             "Vulkan: loading instance functions needs vkGetInstanceProcAddr and a VkInstance");
    InstanceFunctions table;
    table.vkGetInstanceProcAddr = getInstanceProcAddr;
#define LF_VK_LOAD(name)                                                                                     \
    assign(table.name, getInstanceProcAddr(instance, #name));                                                \
    if (!table.name)                                                                                         \
        fail(Errc::Unsupported,                                                                              \
             "Vulkan instance does not provide " #name " (create the instance with apiVersion >= 1.1)");
    LF_VK_INSTANCE_FUNCTIONS(LF_VK_LOAD)
#undef LF_VK_LOAD
#define LF_VK_LOAD_OPTIONAL(name) assign(table.name, getInstanceProcAddr(instance, #name));
    LF_VK_INSTANCE_OPTIONAL_FUNCTIONS(LF_VK_LOAD_OPTIONAL)
#undef LF_VK_LOAD_OPTIONAL
    return table;
}

DeviceFunctions loadDeviceFunctions(const InstanceFunctions& instanceFunctions, VkDevice device) {
    if (!instanceFunctions.vkGetDeviceProcAddr || device == VK_NULL_HANDLE)
        fail(Errc::InvalidArgument,
             "Vulkan: loading device functions needs vkGetDeviceProcAddr and a VkDevice");
    DeviceFunctions table;
    // Device-level pointers skip the loader trampoline: one indirection less on every command.
#define LF_VK_LOAD(name)                                                                                     \
    assign(table.name, instanceFunctions.vkGetDeviceProcAddr(device, #name));                                \
    if (!table.name)                                                                                         \
        fail(Errc::Unsupported, "Vulkan device does not provide " #name);
    LF_VK_DEVICE_FUNCTIONS(LF_VK_LOAD)
#undef LF_VK_LOAD
    return table;
}

} // namespace lf::gpu
