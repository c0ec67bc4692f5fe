#pragma once
// A persistently mapped, host-visible staging buffer used as a ring. Each frame (or hostless submission)
// allocates regions, copies its data in, records copies from them, and closes with endFrame(n); release(m)
// frees every frame <= m once the GPU finished it (the host's "completed frame" number). Allocations wrap
// around the end of the buffer. A request larger than the whole ring, or one that does not fit beside the
// frames still in flight, throws a clear lf::Error (the hostless helpers fall back to a temporary buffer).
#include "Gpu/Buffer.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>

namespace lf::gpu {

class Context;

struct UploadAllocation {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;   // for VkBufferImageCopy::bufferOffset / vkCmdCopyBuffer
    std::span<std::byte> data; // write the upload here
};

class UploadRing {
public:
    UploadRing() = default;
    UploadRing(const Context& context, VkDeviceSize capacity,
               const std::string& name = "lf::gpu::UploadRing");

    // `alignment` must be a power of two; 16 satisfies every copy of the formats the module uses.
    UploadAllocation allocate(VkDeviceSize size, VkDeviceSize alignment = 16);
    // Copies `bytes` into a fresh allocation.
    UploadAllocation upload(std::span<const std::byte> bytes, VkDeviceSize alignment = 16);

    // Tags everything allocated since the previous endFrame with `frame` (frame numbers must not decrease).
    void endFrame(std::uint64_t frame);
    // Frees the regions of every frame <= completedFrame.
    void release(std::uint64_t completedFrame);

    VkDeviceSize capacity() const { return buffer_.size(); }
    VkDeviceSize bytesInFlight() const;
    const Buffer& buffer() const { return buffer_; }

private:
    bool empty() const { return pending_.empty() && !openFrameUsed_; }

    struct PendingFrame {
        std::uint64_t frame;
        VkDeviceSize start; // offset of the frame's first allocation
    };

    Buffer buffer_;
    VkDeviceSize head_ = 0; // next free byte
    VkDeviceSize tail_ = 0; // first byte still in use
    bool openFrameUsed_ = false;
    VkDeviceSize openFrameStart_ = 0;
    std::deque<PendingFrame> pending_;
};

} // namespace lf::gpu
