#include "Render/GpuPasses.hpp"

#include "lf_shaders/Shaders.hpp"

#include <utility>

namespace lf {

gpu::ComputePipeline makeShaderPipeline(const gpu::Context& context, const char* shader,
                                        std::vector<gpu::BindingDesc> bindings, std::uint32_t pushSize) {
    gpu::ComputePipelineDesc desc;
    desc.spirv = shaders::lf_shaders::spirv(shader);
    desc.bindings = std::move(bindings);
    desc.pushConstantSize = pushSize;
    desc.name = shader;
    return gpu::ComputePipeline(context, desc);
}

} // namespace lf
