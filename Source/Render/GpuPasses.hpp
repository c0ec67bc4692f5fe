#pragma once
// Small helpers shared by the GPU renderer's passes: building a pipeline from an embedded shader and
// dispatching one thread per texel of an image.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"

#include <cstdint>
#include <vector>

namespace lf {

constexpr VkPipelineStageFlags kComputeStage = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;

// The pipeline of the embedded shader `shader` (file stem) with set-0 `bindings` and a push block.
gpu::ComputePipeline makeShaderPipeline(const gpu::Context& context, const char* shader,
                                        std::vector<gpu::BindingDesc> bindings, std::uint32_t pushSize);

// Dispatches `pipeline` over width x height with the LF_SCAN_GROUP square work group.
template <class Push>
void dispatchPerTexel(const gpu::ComputePipeline& pipeline, VkCommandBuffer cmd, VkDescriptorSet set,
                      const Push& push, int width, int height);

} // namespace lf

#include "lf_shared.h"

namespace lf {

template <class Push>
void dispatchPerTexel(const gpu::ComputePipeline& pipeline, VkCommandBuffer cmd, VkDescriptorSet set,
                      const Push& push, int width, int height) {
    pipeline.dispatch(cmd, set, push, gpu::groupCount(std::uint32_t(width), LF_SCAN_GROUP),
                      gpu::groupCount(std::uint32_t(height), LF_SCAN_GROUP));
}

} // namespace lf
