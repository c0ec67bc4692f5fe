#pragma once
// A compute pipeline from SPIR-V: entry point "main", specialisation constants, one descriptor set layout and
// one push-constant range. Its descriptor sets come from the DescriptorArena of the submission it is
// dispatched in.
#include "Gpu/Descriptors.hpp"
#include "Gpu/PipelineHandles.hpp"

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lf::gpu {

class Context;

// A 32-bit specialisation constant. GLSL `layout(constant_id = N) const T x` with T = int, uint, float or
// bool; the value is the constant's bit pattern.
struct SpecConstant {
    std::uint32_t id = 0;
    std::uint32_t value = 0;

    static SpecConstant fromUint(std::uint32_t id, std::uint32_t value) { return {id, value}; }
    static SpecConstant fromInt(std::uint32_t id, std::int32_t value) {
        return {id, std::bit_cast<std::uint32_t>(value)};
    }
    static SpecConstant fromFloat(std::uint32_t id, float value) {
        return {id, std::bit_cast<std::uint32_t>(value)};
    }
    static SpecConstant fromBool(std::uint32_t id, bool value) { return {id, value ? 1u : 0u}; }
};

struct ComputePipelineDesc {
    std::span<const std::uint32_t> spirv; // only read during construction
    std::vector<SpecConstant> specConstants;
    std::vector<BindingDesc> bindings;  // set 0
    std::uint32_t pushConstantSize = 0; // bytes, multiple of 4, <= maxPushConstantsSize (>= 128 everywhere)
    std::string name;                   // debug name; also used in error messages
};

class ComputePipeline {
public:
    ComputePipeline() = default;
    ComputePipeline(const Context& context, const ComputePipelineDesc& desc);
    ComputePipeline(ComputePipeline&& other) noexcept = default;
    ComputePipeline& operator=(ComputePipeline&& other) noexcept = default;
    ComputePipeline(const ComputePipeline&) = delete;
    ComputePipeline& operator=(const ComputePipeline&) = delete;

    VkPipeline handle() const { return handles_.pipeline; }
    VkPipelineLayout layout() const { return handles_.layout; }
    VkDescriptorSetLayout setLayout() const {
        return handles_.setLayouts.empty() ? VK_NULL_HANDLE : handles_.setLayouts.front();
    }
    std::uint32_t pushConstantSize() const { return pushConstantSize_; }
    const std::string& name() const { return name_; }

    // A set of this pipeline's layout from `sets`, written with `writes` (or later with writeSet).
    VkDescriptorSet allocateSet(DescriptorArena& sets, std::span<const DescriptorWrite> writes = {}) const {
        return handles_.allocateSet(sets, 0, writes);
    }
    void writeSet(VkDescriptorSet set, std::span<const DescriptorWrite> writes) const;

    // Binds the pipeline and set, pushes `pushData` (size must equal pushConstantSize) and dispatches.
    void dispatch(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData,
                  std::uint32_t groupsX, std::uint32_t groupsY = 1, std::uint32_t groupsZ = 1) const;
    template <typename Push>
    void dispatch(VkCommandBuffer cmd, VkDescriptorSet set, const Push& push, std::uint32_t groupsX,
                  std::uint32_t groupsY = 1, std::uint32_t groupsZ = 1) const {
        dispatch(cmd, set, std::as_bytes(std::span(&push, 1)), groupsX, groupsY, groupsZ);
    }

    // As dispatch, with the group counts read by the device from `args` at `offset` (a
    // VkDispatchIndirectCommand a previous pass wrote; the buffer needs VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT).
    template <typename Push>
    void dispatchIndirect(VkCommandBuffer cmd, VkDescriptorSet set, const Push& push, VkBuffer args,
                          VkDeviceSize offset = 0) const {
        dispatchIndirect(cmd, set, std::as_bytes(std::span(&push, 1)), args, offset);
    }
    void dispatchIndirect(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData,
                          VkBuffer args, VkDeviceSize offset) const;

private:
    void bind(VkCommandBuffer cmd, VkDescriptorSet set, std::span<const std::byte> pushData) const;

    PipelineHandles handles_;
    std::uint32_t pushConstantSize_ = 0;
    std::string name_;
};

// Work groups needed to cover `size` items with groups of `groupSize`.
constexpr std::uint32_t groupCount(std::uint32_t size, std::uint32_t groupSize) {
    return (size + groupSize - 1) / groupSize;
}

} // namespace lf::gpu
