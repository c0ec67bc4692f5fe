#pragma once
// VkResult checking: failures become lf::Error naming the call and the result, never an abort.
#include <vulkan/vulkan.h>

#include <string_view>

namespace lf::gpu {

// "VK_ERROR_OUT_OF_DEVICE_MEMORY", or the number for codes this table does not name.
const char* resultName(VkResult result);

// Throws lf::Error("<what> failed: <result>") unless result is VK_SUCCESS.
void check(VkResult result, std::string_view what);

} // namespace lf::gpu
