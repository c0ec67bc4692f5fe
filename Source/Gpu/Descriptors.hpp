#pragma once
// Descriptor set helpers: the layout description a pipeline is created from, writes, and the arena every
// pass takes its sets from.
#include "Gpu/VulkanFunctions.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>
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

// Descriptor sets of any layout for the work of one submission — a frame in flight, one hostless dispatch —
// or for sets that live as long as their owner. Every pass takes its sets from the arena of the submission it
// records into (docs/architecture.md, "Descriptor sets"); the arena's owner reset()s it once the GPU has
// finished that submission. Pools are made as they are needed and kept across reset(), so a steady frame
// makes none.
class DescriptorArena {
public:
    // Descriptors of each type a pool holds per set it holds (a set that needs more gets a pool of its own).
    static constexpr std::uint32_t kDescriptorsPerSet = 8;

    DescriptorArena() = default;
    // `setsPerPool`: sets one pool holds (the sets a submission usually takes, so it needs one pool).
    DescriptorArena(const Context& context, std::uint32_t setsPerPool, std::string name);
    ~DescriptorArena();
    DescriptorArena(DescriptorArena&& other) noexcept;
    DescriptorArena& operator=(DescriptorArena&& other) noexcept;
    DescriptorArena(const DescriptorArena&) = delete;
    DescriptorArena& operator=(const DescriptorArena&) = delete;

    // A set of `layout`, whose bindings are `bindings` (what the layout was created from: the arena counts
    // the descriptors itself, as drivers report an exhausted pool differently); written with `writes`.
    VkDescriptorSet allocate(VkDescriptorSetLayout layout, std::span<const BindingDesc> bindings,
                             std::span<const DescriptorWrite> writes = {});
    // Frees every set (their submission has completed); the pools stay for the next one.
    void reset();

    bool valid() const { return context_ != nullptr; }
    std::uint32_t setsPerPool() const { return setsPerPool_; }
    std::size_t poolCount() const { return pools_.size(); }

    // The descriptor types a pool holds: samplers, combined image samplers, sampled and storage images,
    // uniform and storage buffers.
    static constexpr std::size_t kTypeCount = 6;
    using Counts = std::array<std::uint32_t, kTypeCount>; // descriptors, per type

private:
    struct Pool {
        VkDescriptorPool handle = VK_NULL_HANDLE;
        std::uint32_t setsLeft = 0;
        Counts capacity{};
        Counts left{};
    };
    std::size_t poolFor(const Counts& need); // a pool with room for a set that needs `need`
    void release() noexcept;

    const Context* context_ = nullptr;
    std::uint32_t setsPerPool_ = 0;
    std::string name_;
    std::vector<Pool> pools_;
    std::size_t current_ = 0; // pools before it are full until reset()
};

} // namespace lf::gpu
