#include "Gpu/Check.hpp"

#include "Core/Error.hpp"

namespace lf::gpu {

const char* resultName(VkResult result) {
    switch (result) {
#define LF_VK_RESULT(name)                                                                                   \
    case name:                                                                                               \
        return #name;
        LF_VK_RESULT(VK_SUCCESS)
        LF_VK_RESULT(VK_NOT_READY)
        LF_VK_RESULT(VK_TIMEOUT)
        LF_VK_RESULT(VK_INCOMPLETE)
        LF_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        LF_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        LF_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        LF_VK_RESULT(VK_ERROR_DEVICE_LOST)
        LF_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        LF_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        LF_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        LF_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        LF_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        LF_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        LF_VK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        LF_VK_RESULT(VK_ERROR_FRAGMENTED_POOL)
        LF_VK_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        LF_VK_RESULT(VK_ERROR_FRAGMENTATION)
        LF_VK_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
        LF_VK_RESULT(VK_ERROR_UNKNOWN)
#undef LF_VK_RESULT
    default:
        return "unnamed VkResult";
    }
}

Errc categoryOf(VkResult result) {
    switch (result) {
    case VK_ERROR_OUT_OF_HOST_MEMORY:
    case VK_ERROR_OUT_OF_DEVICE_MEMORY:
    case VK_ERROR_OUT_OF_POOL_MEMORY:
    case VK_ERROR_FRAGMENTED_POOL:
    case VK_ERROR_FRAGMENTATION:
    case VK_ERROR_TOO_MANY_OBJECTS:
        return Errc::OutOfMemory;
    case VK_ERROR_LAYER_NOT_PRESENT:
    case VK_ERROR_EXTENSION_NOT_PRESENT:
    case VK_ERROR_FEATURE_NOT_PRESENT:
    case VK_ERROR_FORMAT_NOT_SUPPORTED:
    case VK_ERROR_INCOMPATIBLE_DRIVER:
        return Errc::Unsupported;
    case VK_ERROR_VALIDATION_FAILED_EXT:
        return Errc::Internal;
    default:
        return result > VK_SUCCESS ? Errc::Internal : Errc::DeviceLost;
    }
}

void check(VkResult result, std::string_view what) {
    if (result != VK_SUCCESS)
        fail(categoryOf(result), what, " failed: ", resultName(result), " (", static_cast<int>(result), ")");
}

} // namespace lf::gpu
