#pragma once
// Descriptor set helpers: the layout description a pipeline is created from, a small pool, and writes.
#include "Gpu/VulkanFunctions.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace lf::gpu {

class Context;
class Buffer;
class Image;
class Sampler;

struct BindingDesc {
    std::uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    std::uint32_t count = 1;
    VkShaderStageFlags stages = 0; // 0: every stage of the pipeline
};

// One descriptor of a set update. Use the named constructors; the image layout is the one the image will be
// in when the dispatch runs.
struct DescriptorWrite {
    std::uint32_t binding = 0;
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    VkDescriptorImageInfo image{};
    VkDescriptorBufferInfo buffer{};

    static DescriptorWrite storageImage(std::uint32_t binding, const Image& image,
                                        VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL);
    static DescriptorWrite sampledImage(std::uint32_t binding, const Image& image, const Sampler& sampler,
                                        VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    static DescriptorWrite storageBuffer(std::uint32_t binding, const Buffer& buffer, VkDeviceSize offset = 0,
                                         VkDeviceSize range = VK_WHOLE_SIZE);
    static DescriptorWrite uniformBuffer(std::uint32_t binding, const Buffer& buffer, VkDeviceSize offset = 0,
                                         VkDeviceSize range = VK_WHOLE_SIZE);
};

void writeDescriptorSet(const Context& context, VkDescriptorSet set, std::span<const DescriptorWrite> writes);

// A fixed-size pool of sets of one layout. Sets are reset all at once (a pass re-writes its sets when the
// resources they point to change, typically on resize).
class DescriptorAllocator {
public:
    DescriptorAllocator() = default;
    DescriptorAllocator(const Context& context, VkDescriptorSetLayout layout,
                        std::span<const BindingDesc> bindings, std::uint32_t maxSets);
    ~DescriptorAllocator();
    DescriptorAllocator(DescriptorAllocator&& other) noexcept;
    DescriptorAllocator& operator=(DescriptorAllocator&& other) noexcept;
    DescriptorAllocator(const DescriptorAllocator&) = delete;
    DescriptorAllocator& operator=(const DescriptorAllocator&) = delete;

    // Throws lf::Error when all maxSets sets are in use.
    VkDescriptorSet allocate();
    void reset();

private:
    void release() noexcept;

    const Context* context_ = nullptr;
    VkDescriptorSetLayout layout_ = VK_NULL_HANDLE; // not owned
    VkDescriptorPool pool_ = VK_NULL_HANDLE;
    std::uint32_t maxSets_ = 0;
    std::uint32_t used_ = 0;
};

} // namespace lf::gpu
