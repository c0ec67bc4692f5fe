#include "Gpu/UploadRing.hpp"

#include "Core/Assert.hpp"
#include "Core/Error.hpp"

#include <cstring>
#include <optional>

namespace lf::gpu {

UploadRing::UploadRing(const Context& context, VkDeviceSize capacity, const std::string& name)
    : buffer_(context,
              BufferDesc{capacity, VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                         MemoryKind::Upload, name}) {}

UploadAllocation UploadRing::allocate(VkDeviceSize size, VkDeviceSize alignment) {
    const VkDeviceSize capacity = buffer_.size();
    LF_ASSERT(buffer_.valid(), "UploadRing::allocate on an empty ring");
    LF_ASSERT(alignment != 0 && (alignment & (alignment - 1)) == 0, "UploadRing::allocate: alignment ",
              alignment, " is not a power of two");
    LF_ASSERT(size > 0, "UploadRing::allocate: size must be > 0");
    if (size > capacity)
        fail(Errc::InvalidArgument, "UploadRing: an upload of ", size,
             " bytes is larger than the whole ring (", capacity,
             " bytes); create a larger ring or upload through a temporary buffer");
    if (empty())
        head_ = tail_ = 0; // nothing in flight: start over at the front, no fragmentation

    // In flight is [tail, head) when head > tail, or [tail, end) + [0, head) when wrapped (head <= tail with
    // something in flight; head == tail then means completely full).
    const VkDeviceSize aligned = (head_ + alignment - 1) & ~(alignment - 1);
    std::optional<VkDeviceSize> offset;
    if (empty() || head_ > tail_) {
        if (aligned + size <= capacity)
            offset = aligned;
        else if (size <= tail_)
            offset = 0; // wrap; the unused end is reclaimed when the tail passes it
    } else if (head_ < tail_ && aligned + size <= tail_) {
        offset = aligned;
    }
    if (!offset)
        fail(Errc::OutOfMemory, "UploadRing: no room for ", size, " bytes (", bytesInFlight(), " of ",
             capacity, " bytes still in flight); release() completed frames first or create a larger ring");
    head_ = *offset + size;
    if (!openFrameUsed_)
        openFrameStart_ = *offset;
    openFrameUsed_ = true;
    return {buffer_.handle(), *offset,
            buffer_.bytes().subspan(static_cast<std::size_t>(*offset), static_cast<std::size_t>(size))};
}

UploadAllocation UploadRing::upload(std::span<const std::byte> bytes, VkDeviceSize alignment) {
    UploadAllocation allocation = allocate(bytes.size(), alignment);
    std::memcpy(allocation.data.data(), bytes.data(), bytes.size());
    return allocation;
}

void UploadRing::endFrame(std::uint64_t frame) {
    if (!openFrameUsed_)
        return;
    if (!pending_.empty() && frame < pending_.back().frame)
        fail(Errc::InvalidArgument, "UploadRing::endFrame(", frame,
             "): frame numbers must not decrease (last ", pending_.back().frame, ")");
    pending_.push_back({frame, openFrameStart_});
    openFrameUsed_ = false;
}

void UploadRing::release(std::uint64_t completedFrame) {
    while (!pending_.empty() && pending_.front().frame <= completedFrame)
        pending_.pop_front();
    // The oldest byte still in use is where the oldest remaining frame started.
    if (!pending_.empty())
        tail_ = pending_.front().start;
    else if (openFrameUsed_)
        tail_ = openFrameStart_;
    else
        head_ = tail_ = 0;
}

VkDeviceSize UploadRing::bytesInFlight() const {
    if (empty())
        return 0;
    return head_ > tail_ ? head_ - tail_ : buffer_.size() - tail_ + head_;
}

} // namespace lf::gpu
