#pragma once
// Device memory for one resource. One VkDeviceMemory per resource keeps ownership obvious; the counts the
// module needs (tens of resources) are far below maxMemoryAllocationCount.
#include <vulkan/vulkan.h>

namespace lf::gpu {

class Context;

enum class MemoryKind {
    DeviceLocal, // GPU-only: views, maps, intermediate images
    Upload,      // host-visible, coherent, persistently mapped: staging, uniforms (device-local if possible)
    Readback,    // host-visible, coherent, cached when possible: results read by the CPU
};

// Allocates memory satisfying `requirements` for `kind`; throws lf::Error when no type or no memory.
VkDeviceMemory allocateMemory(const Context& context, const VkMemoryRequirements& requirements,
                              MemoryKind kind);

} // namespace lf::gpu
