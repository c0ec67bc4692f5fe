#pragma once
// A VkShaderModule for the time a pipeline is being created (compute and graphics pipelines alike).
#include "Gpu/VulkanFunctions.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace lf::gpu {

class Context;

class ShaderModule {
public:
    // Throws lf::Error naming `owner` when the words are not SPIR-V or the driver rejects them.
    ShaderModule(const Context& context, std::span<const std::uint32_t> spirv, const std::string& owner);
    ~ShaderModule();
    ShaderModule(const ShaderModule&) = delete;
    ShaderModule& operator=(const ShaderModule&) = delete;
    VkShaderModule handle() const { return module_; }

private:
    const Context& context_;
    VkShaderModule module_ = VK_NULL_HANDLE;
};

} // namespace lf::gpu
