#include "Gpu/ValidationMessenger.hpp"

#include "Gpu/Check.hpp"

#include <string>

namespace lf::gpu {

VkDebugUtilsMessengerCreateInfoEXT ValidationMessenger::createInfo() {
    VkDebugUtilsMessengerCreateInfoEXT info{};
    info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
    info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = &ValidationMessenger::callback;
    info.pUserData = this;
    return info;
}

void ValidationMessenger::create(const InstanceFunctions& functions, VkInstance instance) {
    if (!functions.vkCreateDebugUtilsMessengerEXT || messenger_ != VK_NULL_HANDLE)
        return;
    VkDebugUtilsMessengerCreateInfoEXT info = createInfo();
    check(functions.vkCreateDebugUtilsMessengerEXT(instance, &info, nullptr, &messenger_),
          "vkCreateDebugUtilsMessengerEXT");
}

void ValidationMessenger::destroy(const InstanceFunctions& functions, VkInstance instance) {
    if (messenger_ != VK_NULL_HANDLE && functions.vkDestroyDebugUtilsMessengerEXT)
        functions.vkDestroyDebugUtilsMessengerEXT(instance, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
}

VkBool32 VKAPI_PTR ValidationMessenger::callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                 void* user) {
    auto* self = static_cast<ValidationMessenger*>(user);
    const bool isError = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0;
    if (isError)
        ++self->errors_;
    else
        ++self->warnings_;
    if (self->log_) {
        std::string text = "Vulkan validation: ";
        if (data && data->pMessageIdName)
            text += std::string("[") + data->pMessageIdName + "] ";
        text += data && data->pMessage ? data->pMessage : "(no message)";
        // A throwing log callback must not unwind through the driver.
        try {
            self->log_(isError ? LogLevel::Error : LogLevel::Warning, text);
        } catch (...) {
        }
    }
    return VK_FALSE; // never abort the call: the count is what fails a test
}

} // namespace lf::gpu
