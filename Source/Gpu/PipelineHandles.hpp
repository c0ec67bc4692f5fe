#pragma once
// The three Vulkan objects every pipeline owns — its descriptor set layout, its pipeline layout and the
// pipeline — destroyed together. Compute and graphics pipelines hold one, so neither repeats the ownership.
#include "Gpu/VulkanFunctions.hpp"

namespace lf::gpu {

class Context;

struct PipelineHandles {
    PipelineHandles() = default;
    explicit PipelineHandles(const Context& owner) : context(&owner) {}
    ~PipelineHandles() { reset(); }
    PipelineHandles(PipelineHandles&& other) noexcept;
    PipelineHandles& operator=(PipelineHandles&& other) noexcept;
    PipelineHandles(const PipelineHandles&) = delete;
    PipelineHandles& operator=(const PipelineHandles&) = delete;

    // Destroys whatever was created (any may still be null when creation failed half-way).
    void reset() noexcept;

    const Context* context = nullptr;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

} // namespace lf::gpu
