#pragma once
// A VK_EXT_debug_utils messenger that counts validation errors and warnings and forwards them to the log.
// Tests assert errorCount() == 0, so any validation error fails the test that caused it.
#include "Gpu/Log.hpp"
#include "Gpu/VulkanFunctions.hpp"

#include <atomic>
#include <cstdint>
#include <utility>

namespace lf::gpu {

class ValidationMessenger {
public:
    explicit ValidationMessenger(LogCallback log) : log_(std::move(log)) {}
    ValidationMessenger(const ValidationMessenger&) = delete;
    ValidationMessenger& operator=(const ValidationMessenger&) = delete;
    ~ValidationMessenger() = default;

    // For VkInstanceCreateInfo::pNext (catches messages of vkCreateInstance / vkDestroyInstance) and for
    // vkCreateDebugUtilsMessengerEXT. Points at this object: it must outlive the instance or messenger.
    VkDebugUtilsMessengerCreateInfoEXT createInfo();

    // Creates the messenger on instance; destroy() (or the destructor of the owner) removes it.
    void create(const InstanceFunctions& functions, VkInstance instance);
    void destroy(const InstanceFunctions& functions, VkInstance instance);

    std::uint32_t errorCount() const { return errors_.load(); }
    std::uint32_t warningCount() const { return warnings_.load(); }

private:
    static VkBool32 VKAPI_PTR callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                       VkDebugUtilsMessageTypeFlagsEXT types,
                                       const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    LogCallback log_;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    // Layers may call back from any thread that records or submits.
    std::atomic<std::uint32_t> errors_{0};
    std::atomic<std::uint32_t> warnings_{0};
};

} // namespace lf::gpu
