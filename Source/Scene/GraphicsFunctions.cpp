#include "Scene/GraphicsFunctions.hpp"

#include "Core/Error.hpp"
#include "Gpu/Context.hpp"

#include <vector>

namespace lf::scene {

GraphicsFunctions loadGraphicsFunctions(const gpu::Context& context) {
    std::uint32_t count = 0;
    context.vki().vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    context.vki().vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &count, families.data());
    if (context.queueFamily() >= count ||
        (families[context.queueFamily()].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0)
        fail("the rasteriser needs a graphics queue; queue family ", context.queueFamily(), " of ",
             context.deviceName(), " is compute only");
    GraphicsFunctions table;
#define LF_VK_LOAD(name)                                                                                     \
    table.name = reinterpret_cast<PFN_##name>(context.vki().vkGetDeviceProcAddr(context.device(), #name));   \
    if (!table.name)                                                                                         \
        fail("Vulkan device does not provide " #name);
    LF_VK_GRAPHICS_FUNCTIONS(LF_VK_LOAD)
#undef LF_VK_LOAD
    return table;
}

} // namespace lf::scene
