#pragma once
// A VkBuffer with its own memory. Host-visible kinds are persistently mapped for their whole life.
#include "Gpu/Memory.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace lf::gpu {

class Context;

struct BufferDesc {
    VkDeviceSize size = 0;
    VkBufferUsageFlags usage = 0;
    MemoryKind memory = MemoryKind::DeviceLocal;
    std::string name; // debug name (VK_EXT_debug_utils)
};

class Buffer {
public:
    Buffer() = default;
    Buffer(const Context& context, const BufferDesc& desc);
    ~Buffer();
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    bool valid() const { return buffer_ != VK_NULL_HANDLE; }
    // Host-visible buffers only (null otherwise).
    std::byte* mapped() const { return mapped_; }
    std::span<std::byte> bytes() const { return {mapped_, mapped_ ? static_cast<std::size_t>(size_) : 0}; }

    // Copies through the mapping; throws lf::Error for a device-local buffer or an out-of-range span.
    void write(std::span<const std::byte> data, VkDeviceSize offset = 0);
    void read(std::span<std::byte> data, VkDeviceSize offset = 0) const;

    VkDescriptorBufferInfo descriptor(VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE) const {
        return {buffer_, offset, range};
    }

private:
    void checkHostRange(std::size_t bytes, VkDeviceSize offset, const char* what) const;
    void release() noexcept;

    const Context* context_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    std::byte* mapped_ = nullptr;
};

} // namespace lf::gpu
