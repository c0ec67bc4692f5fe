#include "Gpu/Memory.hpp"

#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

namespace lf::gpu {

VkDeviceMemory allocateMemory(const Context& context, const VkMemoryRequirements& requirements,
                              MemoryKind kind) {
    VkMemoryPropertyFlags required = 0;
    VkMemoryPropertyFlags preferred = 0;
    switch (kind) {
    case MemoryKind::DeviceLocal:
        required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        break;
    case MemoryKind::Upload:
        // Coherent so writes through the mapping need no flush; resizable BAR / UMA memory is device-local
        // too.
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        break;
    case MemoryKind::Readback:
        // Cached memory makes CPU reads of results fast; uncached reads are an order of magnitude slower.
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        break;
    }
    VkMemoryAllocateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = context.findMemoryType(requirements.memoryTypeBits, required, preferred);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    check(context.vk().vkAllocateMemory(context.device(), &info, nullptr, &memory), "vkAllocateMemory");
    return memory;
}

} // namespace lf::gpu
