// Context: the parts shared by both modes (device queries, memory types, naming, logging, teardown).
// Creating our own instance/device lives in ContextCreate.cpp, hostless submission in ContextSubmit.cpp.
#include "Gpu/Context.hpp"

#include "Core/Error.hpp"
#include "Gpu/Check.hpp"

#include <algorithm>
#include <cstdio>

namespace lf::gpu {

const char* logLevelName(LogLevel level) {
    switch (level) {
    case LogLevel::Debug:
        return "debug";
    case LogLevel::Info:
        return "info";
    case LogLevel::Warning:
        return "warning";
    default:
        return "error";
    }
}

DeviceRequirements deviceRequirements() {
    return {};
}

namespace {

LogCallback defaultLog(LogCallback log) {
    if (log)
        return log;
    return [](LogLevel level, std::string_view message) {
        if (level >= LogLevel::Warning)
            std::fprintf(stderr, "[lf::gpu %s] %.*s\n", logLevelName(level), static_cast<int>(message.size()),
                         message.data());
    };
}

} // namespace

Context::Context(const ContextOptions& options) : log_(defaultLog(options.log)) {
    try {
        createOwn(options);
        queryDevice();
        createSubmitObjects();
    } catch (...) {
        destroy();
        throw;
    }
    log(LogLevel::Info, concat("Vulkan device: ", deviceName_, " (", deviceTypeName(properties_.deviceType),
                               ", Vulkan ", VK_API_VERSION_MAJOR(apiVersion_), ".",
                               VK_API_VERSION_MINOR(apiVersion_), validation_ ? ", validation on" : "", ")"));
}

Context::Context(const HostVulkan& host, LogCallback log) : log_(defaultLog(std::move(log))) {
    try {
        adopt(host);
        queryDevice();
        createSubmitObjects();
    } catch (...) {
        destroy();
        throw;
    }
}

Context::~Context() {
    destroy();
}

void Context::adopt(const HostVulkan& host) {
    adopted_ = true;
    if (host.instance == VK_NULL_HANDLE || host.physicalDevice == VK_NULL_HANDLE ||
        host.device == VK_NULL_HANDLE || host.queue == VK_NULL_HANDLE || !host.getInstanceProcAddr)
        fail(Errc::InvalidArgument,
             "HostVulkan: instance, physicalDevice, device, queue and getInstanceProcAddr must all be set");
    if (host.apiVersion < VK_API_VERSION_1_1)
        fail(Errc::Unsupported,
             "HostVulkan: the light field module needs an instance created with apiVersion >= 1.1");
    instance_ = host.instance;
    physicalDevice_ = host.physicalDevice;
    device_ = host.device;
    queue_ = host.queue;
    queueFamily_ = host.queueFamily;
    apiVersion_ = host.apiVersion;
    features_ = host.enabledFeatures;
    instanceFunctions_ = loadInstanceFunctions(host.getInstanceProcAddr, instance_);
    if (!host.debugUtils) {
        // Pointers of a disabled extension may be non-null loader trampolines; calling them is invalid.
        instanceFunctions_.vkCreateDebugUtilsMessengerEXT = nullptr;
        instanceFunctions_.vkDestroyDebugUtilsMessengerEXT = nullptr;
        instanceFunctions_.vkSetDebugUtilsObjectNameEXT = nullptr;
        instanceFunctions_.vkCmdBeginDebugUtilsLabelEXT = nullptr;
        instanceFunctions_.vkCmdEndDebugUtilsLabelEXT = nullptr;
    } else {
        messenger_ = std::make_unique<ValidationMessenger>(log_);
        messenger_->create(instanceFunctions_, instance_);
        validation_ = true; // whatever the host's layers report is counted
    }
    deviceFunctions_ = loadDeviceFunctions(instanceFunctions_, device_);

    std::uint32_t familyCount = 0;
    instanceFunctions_.vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    instanceFunctions_.vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount,
                                                                families.data());
    if (queueFamily_ >= familyCount || (families[queueFamily_].queueFlags & VK_QUEUE_COMPUTE_BIT) == 0)
        fail(Errc::InvalidArgument, "HostVulkan: queue family ", queueFamily_, " does not support compute");
}

void Context::queryDevice() {
    VkPhysicalDeviceSubgroupProperties subgroupProperties{};
    subgroupProperties.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES;
    VkPhysicalDeviceProperties2 properties2{};
    properties2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    properties2.pNext = &subgroupProperties;
    instanceFunctions_.vkGetPhysicalDeviceProperties2(physicalDevice_, &properties2);
    properties_ = properties2.properties;
    deviceName_ = properties_.deviceName;
    apiVersion_ = std::min(apiVersion_, properties_.apiVersion);
    subgroup_.size = subgroupProperties.subgroupSize;
    subgroup_.operations = subgroupProperties.supportedOperations;
    subgroup_.inCompute = (subgroupProperties.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0;

    instanceFunctions_.vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memoryProperties_);

    std::uint32_t familyCount = 0;
    instanceFunctions_.vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    instanceFunctions_.vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount,
                                                                families.data());
    timestampValidBits_ = queueFamily_ < familyCount ? families[queueFamily_].timestampValidBits : 0;
    queueFlags_ = queueFamily_ < familyCount ? families[queueFamily_].queueFlags : 0;
}

void Context::destroy() noexcept {
    if (device_ != VK_NULL_HANDLE && deviceFunctions_.vkDestroyDevice) {
        if (fence_ != VK_NULL_HANDLE)
            deviceFunctions_.vkDestroyFence(device_, fence_, nullptr);
        if (commandPool_ != VK_NULL_HANDLE)
            deviceFunctions_.vkDestroyCommandPool(device_, commandPool_, nullptr);
        if (!adopted_) {
            deviceFunctions_.vkDeviceWaitIdle(device_);
            deviceFunctions_.vkDestroyDevice(device_, nullptr);
        }
    }
    fence_ = VK_NULL_HANDLE;
    commandPool_ = VK_NULL_HANDLE;
    device_ = VK_NULL_HANDLE;
    if (instance_ != VK_NULL_HANDLE) {
        if (messenger_)
            messenger_->destroy(instanceFunctions_, instance_);
        if (!adopted_ && instanceFunctions_.vkDestroyInstance)
            instanceFunctions_.vkDestroyInstance(instance_, nullptr);
    }
    instance_ = VK_NULL_HANDLE;
}

std::uint32_t Context::findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required,
                                      VkMemoryPropertyFlags preferred) const {
    std::optional<std::uint32_t> fallback;
    for (std::uint32_t i = 0; i < memoryProperties_.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags flags = memoryProperties_.memoryTypes[i].propertyFlags;
        if ((typeBits & (1u << i)) == 0 || (flags & required) != required)
            continue;
        if ((flags & preferred) == preferred)
            return i;
        if (!fallback)
            fallback = i;
    }
    if (!fallback)
        fail(Errc::Unsupported, "no Vulkan memory type with property flags 0x", std::hex, required,
             " (allowed types 0x", typeBits, ") on ", deviceName_);
    return *fallback;
}

bool Context::formatSupports(VkFormat format, VkFormatFeatureFlags features) const {
    VkFormatProperties properties{};
    instanceFunctions_.vkGetPhysicalDeviceFormatProperties(physicalDevice_, format, &properties);
    return (properties.optimalTilingFeatures & features) == features;
}

void Context::log(LogLevel level, std::string_view message) const {
    if (log_)
        log_(level, message);
}

void Context::setDebugName(VkObjectType type, std::uint64_t handle, std::string_view name) const {
    if (!instanceFunctions_.vkSetDebugUtilsObjectNameEXT || handle == 0 || name.empty())
        return;
    const std::string terminated(name);
    VkDebugUtilsObjectNameInfoEXT info{};
    info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT;
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = terminated.c_str();
    // Naming is best effort: a failure must not turn into an error of the resource being created.
    (void)instanceFunctions_.vkSetDebugUtilsObjectNameEXT(device_, &info);
}

HostVulkan hostVulkanOf(const Context& context) {
    HostVulkan host;
    host.instance = context.instance();
    host.physicalDevice = context.physicalDevice();
    host.device = context.device();
    host.queueFamily = context.queueFamily();
    host.queue = context.queue();
    host.getInstanceProcAddr = context.vki().vkGetInstanceProcAddr;
    host.apiVersion = context.apiVersion();
    host.enabledFeatures = context.features();
    host.debugUtils = context.debugUtilsEnabled();
    return host;
}

} // namespace lf::gpu
