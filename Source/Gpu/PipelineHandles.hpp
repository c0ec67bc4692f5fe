#pragma once
// The Vulkan objects every pipeline owns — its descriptor set layouts, its pipeline layout and the pipeline —
// destroyed together. Compute and graphics pipelines hold one, so neither repeats the ownership.
#include "Gpu/Descriptors.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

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

    // Creates a set layout per entry of `sets` (set i from sets[i]; a binding without stages of its own is
    // visible to `stages`) and the pipeline layout of them and one push-constant range of `pushConstantSize`
    // bytes (none when 0) visible to `stages`. What it created before a failure stays here for reset().
    void createLayout(std::span<const std::vector<BindingDesc>> sets, VkShaderStageFlags stages,
                      std::uint32_t pushConstantSize, const std::string& name);
    // A set of layout `set`, from `sets`, written with `writes`.
    VkDescriptorSet allocateSet(DescriptorArena& sets, std::size_t set,
                                std::span<const DescriptorWrite> writes) const;
    // Destroys whatever was created (any may still be null when creation failed half-way).
    void reset() noexcept;

    const Context* context = nullptr;
    std::vector<VkDescriptorSetLayout> setLayouts;
    std::vector<std::vector<BindingDesc>> setBindings; // setBindings[i]: what setLayouts[i] was made from
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkPipeline pipeline = VK_NULL_HANDLE;
};

} // namespace lf::gpu
