#pragma once
// Which physical device a self-created Context uses. Pure functions so the policy is testable without a GPU.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace lf::gpu {

// Auto: discrete GPU, then integrated, then virtual, then CPU (lavapipe). Gpu / Cpu: only that kind.
enum class DevicePreference { Auto, Gpu, Cpu };

// "auto" | "gpu" | "cpu" (case-insensitive); nullopt for anything else.
std::optional<DevicePreference> parseDevicePreference(std::string_view text);
const char* devicePreferenceName(DevicePreference preference);

// The preference after the LF_DEVICE environment variable (which wins when set); throws lf::Error for an
// unrecognised value rather than silently picking another device.
DevicePreference resolveDevicePreference(DevicePreference requested, const char* environmentValue);

struct DeviceCandidate {
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    std::uint32_t apiVersion = 0;
    bool hasComputeQueue = false;
};

// Index of the best usable candidate (Vulkan 1.1+, a compute queue, matching the preference). Throws
// lf::Error listing what was found when none fits.
std::size_t chooseDevice(std::span<const DeviceCandidate> candidates, DevicePreference preference);

const char* deviceTypeName(VkPhysicalDeviceType type);

} // namespace lf::gpu
