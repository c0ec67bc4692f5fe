#pragma once
// VkResult checking: failures become lf::Error naming the call and the result, never an abort. The one place
// where a Vulkan result becomes an error category.
#include "Core/Error.hpp"

#include <vulkan/vulkan.h>

#include <string_view>

namespace lf::gpu {

// "VK_ERROR_OUT_OF_DEVICE_MEMORY", or the number for codes this table does not name.
const char* resultName(VkResult result);

// The category of a failed call: out of host, device or pool memory -> OutOfMemory; a layer, extension,
// feature, format or driver the device lacks -> Unsupported; a result the library never expects from a
// correct call (validation failed, a status code where it waits without timeout) -> Internal; any other
// error (device lost, initialisation failed, unknown) -> DeviceLost.
Errc categoryOf(VkResult result);

// Throws lf::Error(categoryOf(result), "<what> failed: <result>") unless result is VK_SUCCESS.
void check(VkResult result, std::string_view what);

} // namespace lf::gpu
