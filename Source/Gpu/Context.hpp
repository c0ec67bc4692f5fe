#pragma once
// The Vulkan context of the GPU module: instance, physical device, device, one compute-capable queue, and the
// function tables to use them. Two modes:
//   - own:     Context(ContextOptions) creates everything (hostless tools, tests, samples) and destroys it;
//   - adopted: Context(HostVulkan) uses a host engine's objects and never destroys them.
// Every resource refers to its Context, so a Context is neither copyable nor movable (hold it by value in
// one place or in a unique_ptr) and must outlive the resources made from it.
#include "Gpu/DeviceSelection.hpp"
#include "Gpu/Log.hpp"
#include "Gpu/ValidationMessenger.hpp"
#include "Gpu/VulkanFunctions.hpp"
#include "Gpu/VulkanLibrary.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lf::gpu {

struct ContextOptions {
    DevicePreference device = DevicePreference::Auto;
    // Enables VK_LAYER_KHRONOS_validation and a VK_EXT_debug_utils messenger; creation fails with a clear
    // lf::Error when the layer is not installed.
    bool validation = false;
    // Read LF_DEVICE=auto|gpu|cpu (overrides `device`) and LF_VALIDATION=1 (turns validation on).
    bool useEnvironment = true;
    LogCallback log; // empty: warnings and errors go to stderr
    std::string applicationName = "LightField";
};

// Optional device features the module uses when present. A self-created context enables those the device
// offers; a host reports the ones it enabled.
struct DeviceFeatures {
    bool storageImageReadWithoutFormat = false;
    bool storageImageWriteWithoutFormat = false;
    bool shaderInt16 = false;
    bool fragmentStoresAndAtomics = false; // the node's colour history writes from a fragment shader
};

// What a host must provide before it creates its device: Vulkan 1.1, no extensions, and (optionally) the
// features in `optional` (enable those the device has and report them in HostVulkan::enabledFeatures).
struct DeviceRequirements {
    std::uint32_t apiVersion = VK_API_VERSION_1_1;
    std::vector<const char*> deviceExtensions;
    DeviceFeatures optional{true, true, true, true};
};
DeviceRequirements deviceRequirements();

// A host's Vulkan objects. They must stay valid for the Context's lifetime; the Context never destroys them.
struct HostVulkan {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    std::uint32_t queueFamily = 0; // must support compute
    VkQueue queue = VK_NULL_HANDLE;
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    std::uint32_t apiVersion = VK_API_VERSION_1_1; // the instance's apiVersion
    DeviceFeatures enabledFeatures;
    // The instance enabled VK_EXT_debug_utils: the Context then names its objects and adds its own messenger
    // (so validationErrorCount() works on an adopted device too).
    bool debugUtils = false;
};

struct SubgroupInfo {
    std::uint32_t size = 1;
    VkSubgroupFeatureFlags operations = 0;
    bool inCompute = false; // subgroup operations are available in compute shaders
    bool has(VkSubgroupFeatureFlagBits operation) const { return inCompute && (operations & operation) != 0; }
};

class Context {
public:
    explicit Context(const ContextOptions& options = {});
    explicit Context(const HostVulkan& host, LogCallback log = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    Context(Context&&) = delete;
    Context& operator=(Context&&) = delete;

    const InstanceFunctions& vki() const { return instanceFunctions_; }
    const DeviceFunctions& vk() const { return deviceFunctions_; }
    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    VkQueueFlags queueFlags() const { return queueFlags_; } // of the queue's family: compute, maybe graphics
    bool adopted() const { return adopted_; }

    const std::string& deviceName() const { return deviceName_; }
    VkPhysicalDeviceType deviceType() const { return properties_.deviceType; }
    bool isCpuDevice() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }
    std::uint32_t apiVersion() const { return apiVersion_; } // min(instance, device)
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
    const DeviceFeatures& features() const { return features_; } // enabled
    const SubgroupInfo& subgroup() const { return subgroup_; }

    // Timestamps on this queue: timestampValidBits > 0 and a non-zero period.
    bool timestampsSupported() const {
        return timestampValidBits_ > 0 && properties_.limits.timestampPeriod > 0;
    }
    std::uint32_t timestampValidBits() const { return timestampValidBits_; }
    float timestampPeriodNs() const { return properties_.limits.timestampPeriod; }

    // Memory type index with all `required` flags, preferring one that also has `preferred`; throws if none.
    std::uint32_t findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred = 0) const;
    // Whether `format` supports all `features` with optimal tiling.
    bool formatSupports(VkFormat format, VkFormatFeatureFlags features) const;

    void log(LogLevel level, std::string_view message) const;

    bool validationEnabled() const { return validation_; }
    bool debugUtilsEnabled() const { return instanceFunctions_.vkSetDebugUtilsObjectNameEXT != nullptr; }
    std::uint32_t validationErrorCount() const { return messenger_ ? messenger_->errorCount() : 0; }
    std::uint32_t validationWarningCount() const { return messenger_ ? messenger_->warningCount() : 0; }

    // Names an object for validation messages and debuggers; a no-op without VK_EXT_debug_utils.
    void setDebugName(VkObjectType type, std::uint64_t handle, std::string_view name) const;
    template <typename Handle>
    void setDebugName(VkObjectType type, Handle handle, std::string_view name) const {
        setDebugName(type, reinterpret_cast<std::uint64_t>(handle), name);
    }

    // Hostless execution: records `record` into an internal command buffer, submits it to the queue and
    // waits. Returns the submission's number (1, 2, ...), e.g. for UploadRing::endFrame / release. Serialised
    // by a mutex; in adopted mode the host must not use the queue concurrently (Vulkan queues are not
    // thread-safe).
    std::uint64_t submitAndWait(const std::function<void(VkCommandBuffer)>& record);
    std::uint64_t completedSubmissions() const { return submissions_; }

private:
    void createOwn(const ContextOptions& options);
    void adopt(const HostVulkan& host);
    void queryDevice();
    void createSubmitObjects();
    void destroy() noexcept;

    LogCallback log_;
    std::optional<VulkanLibrary> library_;
    std::unique_ptr<ValidationMessenger> messenger_;
    InstanceFunctions instanceFunctions_;
    DeviceFunctions deviceFunctions_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::uint32_t queueFamily_ = 0;
    VkQueueFlags queueFlags_ = 0;
    bool adopted_ = false;
    bool validation_ = false;

    std::string deviceName_;
    std::uint32_t apiVersion_ = 0;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memoryProperties_{};
    DeviceFeatures features_;
    SubgroupInfo subgroup_;
    std::uint32_t timestampValidBits_ = 0;

    std::mutex submitMutex_;
    VkCommandPool commandPool_ = VK_NULL_HANDLE;
    VkCommandBuffer commandBuffer_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    std::uint64_t submissions_ = 0;
};

// The objects of `context` as a host hands them to something that adopts them (a node, another Context):
// what a host built on an own Context passes on.
HostVulkan hostVulkanOf(const Context& context);

} // namespace lf::gpu
