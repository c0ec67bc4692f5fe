// Context's own mode: dlopen the loader, create instance (+ validation), pick a device, create it with one
// compute-capable queue and the optional features the device offers.
#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace lf::gpu {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool environmentFlag(const char* name) {
    const char* value = std::getenv(name);
    return value &&
           (std::strcmp(value, "1") == 0 || std::strcmp(value, "true") == 0 || std::strcmp(value, "on") == 0);
}

bool hasLayer(const GlobalFunctions& global, const char* layer) {
    std::uint32_t count = 0;
    check(global.vkEnumerateInstanceLayerProperties(&count, nullptr), "vkEnumerateInstanceLayerProperties");
    std::vector<VkLayerProperties> layers(count);
    check(global.vkEnumerateInstanceLayerProperties(&count, layers.data()),
          "vkEnumerateInstanceLayerProperties");
    return std::any_of(layers.begin(), layers.begin() + count,
                       [&](const VkLayerProperties& p) { return std::strcmp(p.layerName, layer) == 0; });
}

bool hasInstanceExtension(const GlobalFunctions& global, const char* layer, const char* extension) {
    std::uint32_t count = 0;
    if (global.vkEnumerateInstanceExtensionProperties(layer, &count, nullptr) != VK_SUCCESS)
        return false;
    std::vector<VkExtensionProperties> extensions(count);
    if (global.vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()) != VK_SUCCESS)
        return false;
    return std::any_of(extensions.begin(), extensions.begin() + count, [&](const VkExtensionProperties& p) {
        return std::strcmp(p.extensionName, extension) == 0;
    });
}

std::vector<VkQueueFamilyProperties> queueFamilies(const InstanceFunctions& vki, VkPhysicalDevice device) {
    std::uint32_t count = 0;
    vki.vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vki.vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    return families;
}

// A family that can compute and draw (the hostless runner composites with a graphics pass), with
// timestamps if there is one; else a compute family with timestamps; else the first compute family.
std::optional<std::uint32_t> pickQueueFamily(const std::vector<VkQueueFamilyProperties>& families) {
    std::optional<std::uint32_t> best;
    int bestScore = -1;
    for (std::uint32_t i = 0; i < families.size(); ++i) {
        if ((families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) == 0 || families[i].queueCount == 0)
            continue;
        const int score = ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0 ? 2 : 0) +
                          (families[i].timestampValidBits > 0 ? 1 : 0);
        if (score > bestScore) {
            best = i;
            bestScore = score;
        }
    }
    return best;
}

} // namespace

void Context::createOwn(const ContextOptions& options) {
    const DevicePreference preference =
        options.useEnvironment ? resolveDevicePreference(options.device, std::getenv("LF_DEVICE"))
                               : options.device;
    validation_ = options.validation || (options.useEnvironment && environmentFlag("LF_VALIDATION"));

    library_.emplace();
    const GlobalFunctions global = loadGlobalFunctions(library_->getInstanceProcAddr());
    std::uint32_t loaderVersion = VK_API_VERSION_1_0;
    check(global.vkEnumerateInstanceVersion(&loaderVersion), "vkEnumerateInstanceVersion");
    if (loaderVersion < VK_API_VERSION_1_1)
        fail(Errc::Unsupported, "the Vulkan loader is version ", VK_API_VERSION_MAJOR(loaderVersion), ".",
             VK_API_VERSION_MINOR(loaderVersion), "; the light field module needs Vulkan 1.1");

    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    if (validation_) {
        if (!hasLayer(global, kValidationLayer))
            fail(Errc::Unsupported,
                 "Vulkan validation was requested (ContextOptions::validation or LF_VALIDATION=1) but ",
                 kValidationLayer, " is not installed; install vulkan-validationlayers");
        layers.push_back(kValidationLayer);
    }
    const bool debugUtils =
        hasInstanceExtension(global, nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
        (validation_ && hasInstanceExtension(global, kValidationLayer, VK_EXT_DEBUG_UTILS_EXTENSION_NAME));
    if (debugUtils)
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    else if (validation_)
        fail(Errc::Unsupported,
             "Vulkan validation was requested but VK_EXT_debug_utils is unavailable, so validation messages "
             "could not be counted");
    if (validation_)
        messenger_ = std::make_unique<ValidationMessenger>(log_);

    VkApplicationInfo application{};
    application.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    application.pApplicationName = options.applicationName.c_str();
    application.pEngineName = "LightField";
    // The highest version we may use; the device's own version caps it later.
    application.apiVersion = std::min<std::uint32_t>(loaderVersion, VK_API_VERSION_1_3);
    apiVersion_ = application.apiVersion;

    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{};
    VkInstanceCreateInfo instanceInfo{};
    instanceInfo.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    if (messenger_) {
        messengerInfo = messenger_->createInfo(); // also reports on vkCreateInstance / vkDestroyInstance
        instanceInfo.pNext = &messengerInfo;
    }
    instanceInfo.pApplicationInfo = &application;
    instanceInfo.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    instanceInfo.ppEnabledLayerNames = layers.data();
    instanceInfo.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    instanceInfo.ppEnabledExtensionNames = extensions.data();
    const VkResult created = global.vkCreateInstance(&instanceInfo, nullptr, &instance_);
    if (created == VK_ERROR_INCOMPATIBLE_DRIVER)
        fail(Errc::Unsupported,
             "no Vulkan device found; install mesa-vulkan-drivers for the CPU device (lavapipe) "
             "(vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER)");
    check(created, "vkCreateInstance");
    instanceFunctions_ = loadInstanceFunctions(library_->getInstanceProcAddr(), instance_);
    if (messenger_)
        messenger_->create(instanceFunctions_, instance_);

    std::uint32_t deviceCount = 0;
    const VkResult enumerated =
        instanceFunctions_.vkEnumeratePhysicalDevices(instance_, &deviceCount, nullptr);
    if (enumerated != VK_SUCCESS && enumerated != VK_INCOMPLETE)
        deviceCount =
            0; // the loader reports "no ICD" as an initialisation failure: same message as no device
    std::vector<VkPhysicalDevice> devices(deviceCount);
    if (deviceCount > 0)
        check(instanceFunctions_.vkEnumeratePhysicalDevices(instance_, &deviceCount, devices.data()),
              "vkEnumeratePhysicalDevices");
    std::vector<DeviceCandidate> candidates;
    for (VkPhysicalDevice device : devices) {
        VkPhysicalDeviceProperties properties{};
        instanceFunctions_.vkGetPhysicalDeviceProperties(device, &properties);
        candidates.push_back({properties.deviceName, properties.deviceType, properties.apiVersion,
                              pickQueueFamily(queueFamilies(instanceFunctions_, device)).has_value()});
    }
    physicalDevice_ = devices[chooseDevice(candidates, preference)];
    queueFamily_ = *pickQueueFamily(queueFamilies(instanceFunctions_, physicalDevice_));

    VkPhysicalDeviceFeatures available{};
    instanceFunctions_.vkGetPhysicalDeviceFeatures(physicalDevice_, &available);
    VkPhysicalDeviceFeatures enabled{};
    enabled.shaderStorageImageReadWithoutFormat = available.shaderStorageImageReadWithoutFormat;
    enabled.shaderStorageImageWriteWithoutFormat = available.shaderStorageImageWriteWithoutFormat;
    enabled.shaderInt16 = available.shaderInt16;
    enabled.fragmentStoresAndAtomics = available.fragmentStoresAndAtomics;
    features_.storageImageReadWithoutFormat = enabled.shaderStorageImageReadWithoutFormat == VK_TRUE;
    features_.storageImageWriteWithoutFormat = enabled.shaderStorageImageWriteWithoutFormat == VK_TRUE;
    features_.shaderInt16 = enabled.shaderInt16 == VK_TRUE;
    features_.fragmentStoresAndAtomics = enabled.fragmentStoresAndAtomics == VK_TRUE;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{};
    queueInfo.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo{};
    deviceInfo.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    deviceInfo.pEnabledFeatures = &enabled;
    check(instanceFunctions_.vkCreateDevice(physicalDevice_, &deviceInfo, nullptr, &device_),
          "vkCreateDevice");
    deviceFunctions_ = loadDeviceFunctions(instanceFunctions_, device_);
    deviceFunctions_.vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
}

} // namespace lf::gpu
