#include "Gpu/ShaderModule.hpp"

#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

namespace lf::gpu {

namespace {
constexpr std::uint32_t kSpirvMagic = 0x07230203u;
}

ShaderModule::ShaderModule(const Context& context, std::span<const std::uint32_t> spirv,
                           const std::string& owner)
    : context_(context) {
    if (spirv.size() < 5 || spirv[0] != kSpirvMagic)
        fail(Errc::InvalidArgument, owner, ": the code is not SPIR-V (", spirv.size(), " words",
             spirv.empty() ? "" : ", wrong magic number", ")");
    VkShaderModuleCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    info.codeSize = spirv.size_bytes();
    info.pCode = spirv.data();
    check(context.vk().vkCreateShaderModule(context.device(), &info, nullptr, &module_),
          concat("vkCreateShaderModule (", owner, ")"));
}

ShaderModule::~ShaderModule() {
    context_.vk().vkDestroyShaderModule(context_.device(), module_, nullptr);
}

} // namespace lf::gpu
