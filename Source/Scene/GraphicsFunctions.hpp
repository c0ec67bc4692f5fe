#pragma once
// The mesh-drawing entry points the rasteriser needs beyond the Gpu module's tables (which hold the render
// pass, pipeline and dynamic-state ones), loaded from a Context's device (so an adopted host device works
// too). Like the Gpu tables: no globals, no linking.
#include "Gpu/VulkanFunctions.hpp"

#define LF_VK_GRAPHICS_FUNCTIONS(X)                                                                          \
    X(vkCmdBindVertexBuffers)                                                                                \
    X(vkCmdBindIndexBuffer)                                                                                  \
    X(vkCmdDrawIndexed)

namespace lf::gpu {
class Context;
}

namespace lf::scene {

struct GraphicsFunctions {
#define LF_VK_DECLARE_MEMBER(name) PFN_##name name = nullptr;
    LF_VK_GRAPHICS_FUNCTIONS(LF_VK_DECLARE_MEMBER)
#undef LF_VK_DECLARE_MEMBER
};

// Throws lf::Error naming the first entry point the device does not provide, or when the context's queue
// cannot run graphics work.
GraphicsFunctions loadGraphicsFunctions(const gpu::Context& context);

} // namespace lf::scene
