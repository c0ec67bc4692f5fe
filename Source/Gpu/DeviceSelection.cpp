#include "Gpu/DeviceSelection.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cctype>

namespace lf::gpu {

namespace {

bool isGpuType(VkPhysicalDeviceType type) {
    return type == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU || type == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ||
           type == VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU;
}

// Lower is better; nullopt means the preference excludes the type.
std::optional<int> rank(VkPhysicalDeviceType type, DevicePreference preference) {
    if (preference == DevicePreference::Cpu)
        return type == VK_PHYSICAL_DEVICE_TYPE_CPU ? std::optional<int>(0) : std::nullopt;
    if (preference == DevicePreference::Gpu && !isGpuType(type))
        return std::nullopt;
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return 3;
    default:
        return 4;
    }
}

} // namespace

std::optional<DevicePreference> parseDevicePreference(std::string_view text) {
    std::string lower(text);
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "auto")
        return DevicePreference::Auto;
    if (lower == "gpu")
        return DevicePreference::Gpu;
    if (lower == "cpu")
        return DevicePreference::Cpu;
    return std::nullopt;
}

const char* devicePreferenceName(DevicePreference preference) {
    switch (preference) {
    case DevicePreference::Gpu:
        return "gpu";
    case DevicePreference::Cpu:
        return "cpu";
    default:
        return "auto";
    }
}

DevicePreference resolveDevicePreference(DevicePreference requested, const char* environmentValue) {
    if (!environmentValue || !*environmentValue)
        return requested;
    if (auto parsed = parseDevicePreference(environmentValue))
        return *parsed;
    fail(Errc::InvalidArgument, "LF_DEVICE='", environmentValue,
         "' is not a device choice: use auto, gpu or cpu");
}

std::size_t chooseDevice(std::span<const DeviceCandidate> candidates, DevicePreference preference) {
    if (candidates.empty())
        fail(Errc::Unsupported,
             "no Vulkan device found; install mesa-vulkan-drivers for the CPU device (lavapipe)");
    std::optional<std::size_t> best;
    int bestRank = 0;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const DeviceCandidate& candidate = candidates[i];
        if (candidate.apiVersion < VK_API_VERSION_1_1 || !candidate.hasComputeQueue)
            continue;
        std::optional<int> r = rank(candidate.type, preference);
        // Ties keep the first: the loader's order (which device-select layers may already have sorted).
        if (r && (!best || *r < bestRank)) {
            best = i;
            bestRank = *r;
        }
    }
    if (best)
        return *best;
    std::string found;
    for (const DeviceCandidate& candidate : candidates)
        found += concat(found.empty() ? "" : "; ", candidate.name, " (", deviceTypeName(candidate.type),
                        ", Vulkan ", VK_API_VERSION_MAJOR(candidate.apiVersion), ".",
                        VK_API_VERSION_MINOR(candidate.apiVersion),
                        candidate.hasComputeQueue ? "" : ", no compute queue", ")");
    fail(Errc::Unsupported, "no Vulkan device matches device preference '", devicePreferenceName(preference),
         "' (needs Vulkan 1.1 and a compute queue; found: ", found,
         "); set LF_DEVICE=auto, or install mesa-vulkan-drivers for the CPU device (lavapipe)");
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return "CPU";
    default:
        return "other";
    }
}

} // namespace lf::gpu
