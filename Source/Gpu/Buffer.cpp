#include "Gpu/Buffer.hpp"

#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <cstring>
#include <utility>

namespace lf::gpu {

Buffer::Buffer(const Context& context, const BufferDesc& desc) : context_(&context), size_(desc.size) {
    if (desc.size == 0)
        fail(Errc::InvalidArgument, "Buffer '", desc.name, "': size must be > 0");
    const DeviceFunctions& vk = context.vk();
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = desc.size;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(vk.vkCreateBuffer(context.device(), &info, nullptr, &buffer_), "vkCreateBuffer");
    try {
        VkMemoryRequirements requirements{};
        vk.vkGetBufferMemoryRequirements(context.device(), buffer_, &requirements);
        memory_ = allocateMemory(context, requirements, desc.memory);
        check(vk.vkBindBufferMemory(context.device(), buffer_, memory_, 0), "vkBindBufferMemory");
        if (desc.memory != MemoryKind::DeviceLocal) {
            void* pointer = nullptr;
            check(vk.vkMapMemory(context.device(), memory_, 0, VK_WHOLE_SIZE, 0, &pointer), "vkMapMemory");
            mapped_ = static_cast<std::byte*>(pointer);
        }
    } catch (...) {
        release();
        throw;
    }
    context.setDebugName(VK_OBJECT_TYPE_BUFFER, buffer_, desc.name);
}

Buffer::~Buffer() {
    release();
}

Buffer::Buffer(Buffer&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)), buffer_(std::exchange(other.buffer_, VK_NULL_HANDLE)),
      memory_(std::exchange(other.memory_, VK_NULL_HANDLE)), size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, nullptr)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, nullptr);
    }
    return *this;
}

void Buffer::release() noexcept {
    if (!context_)
        return;
    const DeviceFunctions& vk = context_->vk();
    // Unmapping is implicit in vkFreeMemory.
    if (buffer_ != VK_NULL_HANDLE)
        vk.vkDestroyBuffer(context_->device(), buffer_, nullptr);
    if (memory_ != VK_NULL_HANDLE)
        vk.vkFreeMemory(context_->device(), memory_, nullptr);
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
}

void Buffer::checkHostRange(std::size_t bytes, VkDeviceSize offset, const char* what) const {
    if (!mapped_)
        fail(Errc::InvalidArgument, "Buffer::", what,
             ": the buffer is not host-visible (use MemoryKind::Upload or Readback)");
    if (offset > size_ || bytes > size_ - offset)
        fail(Errc::InvalidArgument, "Buffer::", what, ": ", bytes, " bytes at offset ", offset,
             " exceed the buffer's ", size_, " bytes");
}

void Buffer::write(std::span<const std::byte> data, VkDeviceSize offset) {
    checkHostRange(data.size(), offset, "write");
    if (!data.empty())
        std::memcpy(mapped_ + offset, data.data(), data.size());
}

void Buffer::read(std::span<std::byte> data, VkDeviceSize offset) const {
    checkHostRange(data.size(), offset, "read");
    if (!data.empty())
        std::memcpy(data.data(), mapped_ + offset, data.size());
}

} // namespace lf::gpu
