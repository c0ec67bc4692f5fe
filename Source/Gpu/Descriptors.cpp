#include "Gpu/Descriptors.hpp"

#include "Core/Error.hpp"
#include "Gpu/Buffer.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"

#include <map>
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

DescriptorAllocator::DescriptorAllocator(const Context& context, VkDescriptorSetLayout layout,
                                         std::span<const BindingDesc> bindings, std::uint32_t maxSets)
    : context_(&context), layout_(layout), maxSets_(maxSets) {
    if (maxSets == 0)
        fail("DescriptorAllocator: maxSets must be > 0");
    std::map<VkDescriptorType, std::uint32_t> counts;
    for (const BindingDesc& binding : bindings)
        counts[binding.type] += binding.count * maxSets;
    std::vector<VkDescriptorPoolSize> sizes;
    for (const auto& [type, count] : counts)
        sizes.push_back({type, count});
    VkDescriptorPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    info.maxSets = maxSets;
    info.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    info.pPoolSizes = sizes.data();
    check(context.vk().vkCreateDescriptorPool(context.device(), &info, nullptr, &pool_),
          "vkCreateDescriptorPool");
}

DescriptorAllocator::~DescriptorAllocator() {
    release();
}

DescriptorAllocator::DescriptorAllocator(DescriptorAllocator&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)), layout_(std::exchange(other.layout_, VK_NULL_HANDLE)),
      pool_(std::exchange(other.pool_, VK_NULL_HANDLE)), maxSets_(std::exchange(other.maxSets_, 0)),
      used_(std::exchange(other.used_, 0)) {}

DescriptorAllocator& DescriptorAllocator::operator=(DescriptorAllocator&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        layout_ = std::exchange(other.layout_, VK_NULL_HANDLE);
        pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
        maxSets_ = std::exchange(other.maxSets_, 0);
        used_ = std::exchange(other.used_, 0);
    }
    return *this;
}

void DescriptorAllocator::release() noexcept {
    if (context_ && pool_ != VK_NULL_HANDLE)
        context_->vk().vkDestroyDescriptorPool(context_->device(), pool_, nullptr);
    pool_ = VK_NULL_HANDLE;
}

VkDescriptorSet DescriptorAllocator::allocate() {
    if (pool_ == VK_NULL_HANDLE)
        fail("DescriptorAllocator::allocate on an empty allocator");
    // Checked here: exhausting a pool is otherwise reported differently by every driver.
    if (used_ >= maxSets_)
        fail("DescriptorAllocator: all ", maxSets_, " descriptor sets are in use; raise maxSets or reset()");
    VkDescriptorSetAllocateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    info.descriptorPool = pool_;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout_;
    VkDescriptorSet set = VK_NULL_HANDLE;
    check(context_->vk().vkAllocateDescriptorSets(context_->device(), &info, &set),
          "vkAllocateDescriptorSets");
    ++used_;
    return set;
}

void DescriptorAllocator::reset() {
    if (pool_ != VK_NULL_HANDLE)
        check(context_->vk().vkResetDescriptorPool(context_->device(), pool_, 0), "vkResetDescriptorPool");
    used_ = 0;
}

} // namespace lf::gpu
