#include "Gpu/Descriptors.hpp"

#include "Core/Assert.hpp"
#include "Core/Error.hpp"
#include "Gpu/Buffer.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace lf::gpu {

DescriptorWrite DescriptorWrite::storageImage(std::uint32_t binding, const Image& image,
                                              VkImageLayout layout) {
    DescriptorWrite write;
    write.binding = binding;
    write.type = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    write.image = image.descriptor(layout);
    return write;
}

DescriptorWrite DescriptorWrite::sampledImage(std::uint32_t binding, const Image& image,
                                              const Sampler& sampler, VkImageLayout layout) {
    DescriptorWrite write;
    write.binding = binding;
    write.type = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.image = image.descriptor(layout, sampler.handle());
    return write;
}

DescriptorWrite DescriptorWrite::storageBuffer(std::uint32_t binding, const Buffer& buffer,
                                               VkDeviceSize offset, VkDeviceSize range) {
    DescriptorWrite write;
    write.binding = binding;
    write.type = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    write.buffer = buffer.descriptor(offset, range);
    return write;
}

DescriptorWrite DescriptorWrite::uniformBuffer(std::uint32_t binding, const Buffer& buffer,
                                               VkDeviceSize offset, VkDeviceSize range) {
    DescriptorWrite write = storageBuffer(binding, buffer, offset, range);
    write.type = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    return write;
}

void writeDescriptorSet(const Context& context, VkDescriptorSet set,
                        std::span<const DescriptorWrite> writes) {
    std::vector<VkWriteDescriptorSet> infos;
    infos.reserve(writes.size());
    for (const DescriptorWrite& write : writes) {
        VkWriteDescriptorSet info{};
        info.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        info.dstSet = set;
        info.dstBinding = write.binding;
        info.descriptorCount = 1;
        info.descriptorType = write.type;
        const bool isBuffer = write.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER ||
                              write.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER ||
                              write.type == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER_DYNAMIC ||
                              write.type == VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
        if (isBuffer)
            info.pBufferInfo = &write.buffer;
        else
            info.pImageInfo = &write.image;
        infos.push_back(info);
    }
    context.vk().vkUpdateDescriptorSets(context.device(), static_cast<std::uint32_t>(infos.size()),
                                        infos.data(), 0, nullptr);
}

namespace {

constexpr std::array<VkDescriptorType, 6> kPoolTypes{
    VK_DESCRIPTOR_TYPE_SAMPLER,        VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
    VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE,  VK_DESCRIPTOR_TYPE_STORAGE_IMAGE,
    VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};

std::size_t typeIndex(VkDescriptorType type) {
    for (std::size_t i = 0; i < kPoolTypes.size(); ++i)
        if (kPoolTypes[i] == type)
            return i;
    LF_ASSERT(false, "DescriptorArena: descriptor type ", int(type), " is not one a pool holds");
    return 0;
}

// Descriptors of each type one set of `bindings` takes.
DescriptorArena::Counts needOf(std::span<const BindingDesc> bindings) {
    DescriptorArena::Counts need{};
    for (const BindingDesc& binding : bindings)
        need[typeIndex(binding.type)] += binding.count;
    return need;
}

} // namespace

DescriptorArena::DescriptorArena(const Context& context, std::uint32_t setsPerPool, std::string name)
    : context_(&context), setsPerPool_(setsPerPool), name_(std::move(name)) {
    static_assert(kPoolTypes.size() == kTypeCount);
    LF_ASSERT(setsPerPool > 0, "DescriptorArena '", name_, "': setsPerPool must be > 0");
}

DescriptorArena::~DescriptorArena() {
    release();
}

DescriptorArena::DescriptorArena(DescriptorArena&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)), setsPerPool_(std::exchange(other.setsPerPool_, 0)),
      name_(std::move(other.name_)), pools_(std::exchange(other.pools_, {})),
      current_(std::exchange(other.current_, 0)) {}

DescriptorArena& DescriptorArena::operator=(DescriptorArena&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        setsPerPool_ = std::exchange(other.setsPerPool_, 0);
        name_ = std::move(other.name_);
        pools_ = std::exchange(other.pools_, {});
        current_ = std::exchange(other.current_, 0);
    }
    return *this;
}

void DescriptorArena::release() noexcept {
    if (context_)
        for (const Pool& pool : pools_)
            context_->vk().vkDestroyDescriptorPool(context_->device(), pool.handle, nullptr);
    pools_.clear();
    current_ = 0;
}

std::size_t DescriptorArena::poolFor(const Counts& need) {
    const auto fits = [&](const Pool& pool) {
        if (pool.setsLeft == 0)
            return false;
        for (std::size_t t = 0; t < kTypeCount; ++t)
            if (pool.left[t] < need[t])
                return false;
        return true;
    };
    // Pools before current_ are full; the last pool may be one made for an outsized set.
    for (std::size_t i = current_; i < pools_.size(); ++i)
        if (fits(pools_[i]))
            return i;

    Pool pool;
    pool.setsLeft = setsPerPool_;
    std::vector<VkDescriptorPoolSize> sizes;
    for (std::size_t t = 0; t < kTypeCount; ++t) {
        pool.capacity[t] = std::max(setsPerPool_ * kDescriptorsPerSet, need[t]);
        sizes.push_back({kPoolTypes[t], pool.capacity[t]});
    }
    pool.left = pool.capacity;
    pools_.reserve(pools_.size() + 1); // so that the pool cannot leak between creation and push_back
    VkDescriptorPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    info.maxSets = setsPerPool_;
    info.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    info.pPoolSizes = sizes.data();
    check(context_->vk().vkCreateDescriptorPool(context_->device(), &info, nullptr, &pool.handle),
          concat("vkCreateDescriptorPool (", name_, ")"));
    context_->setDebugName(VK_OBJECT_TYPE_DESCRIPTOR_POOL, pool.handle, name_);
    pools_.push_back(pool);
    return pools_.size() - 1;
}

VkDescriptorSet DescriptorArena::allocate(VkDescriptorSetLayout layout, std::span<const BindingDesc> bindings,
                                          std::span<const DescriptorWrite> writes) {
    LF_ASSERT(valid(), "DescriptorArena::allocate on an empty arena");
    LF_ASSERT(layout != VK_NULL_HANDLE, "DescriptorArena '", name_, "': a set of a null layout");
    const Counts need = needOf(bindings);
    Pool& pool = pools_[poolFor(need)];
    VkDescriptorSetAllocateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    info.descriptorPool = pool.handle;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    check(context_->vk().vkAllocateDescriptorSets(context_->device(), &info, &set),
          concat("vkAllocateDescriptorSets (", name_, ")"));
    --pool.setsLeft;
    for (std::size_t t = 0; t < kTypeCount; ++t)
        pool.left[t] -= need[t];
    // Only a pool with no set left is skipped from now on: one short of a type may still fit a smaller set.
    while (current_ < pools_.size() && pools_[current_].setsLeft == 0)
        ++current_;
    if (!writes.empty())
        writeDescriptorSet(*context_, set, writes);
    return set;
}

void DescriptorArena::reset() {
    for (Pool& pool : pools_) {
        check(context_->vk().vkResetDescriptorPool(context_->device(), pool.handle, 0),
              concat("vkResetDescriptorPool (", name_, ")"));
        pool.setsLeft = setsPerPool_;
        pool.left = pool.capacity;
    }
    current_ = 0;
}

} // namespace lf::gpu
