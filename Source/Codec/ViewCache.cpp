#include "Codec/ViewCache.hpp"

#include <algorithm>

namespace lf::codec {

std::size_t frameBytes(const YuvFrame& frame) {
    std::size_t bytes = 0;
    for (int plane = 0; plane < 3; ++plane) {
        bytes += frame.planes8[plane].size() + frame.planes16[plane].size() * sizeof(std::uint16_t);
    }
    return bytes;
}

ViewCache::ViewCache(DecodeFunction decode, std::size_t budgetBytes)
    : decode_(std::move(decode)), budget_(budgetBytes), worker_([this] { workerLoop(); }) {}

ViewCache::~ViewCache() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        queue_.clear();
    }
    changed_.notify_all();
    worker_.join();
}

std::shared_ptr<const YuvFrame> ViewCache::request(std::uint32_t view) {
    std::unique_lock lock(mutex_);
    for (;;) {
        if (auto found = entries_.find(view); found != entries_.end()) {
            ++stats_.hits;
            touchLocked(found->second);
            return found->second.frame;
        }
        if (!inFlight_.count(view)) {
            break;
        }
        // The worker is decoding it: wait rather than decode it twice. If its decode fails, or the frame
        // was too large to keep, the loop decodes it here.
        changed_.wait(lock, [&] { return !inFlight_.count(view); });
        if (entries_.count(view)) {
            continue;
        }
        break;
    }
    ++stats_.misses;
    inFlight_.insert(view);
    lock.unlock();
    return decodeUnlocked(view, false);
}

void ViewCache::prefetch(std::span<const std::uint32_t> views) {
    {
        std::lock_guard lock(mutex_);
        queue_.assign(views.begin(), views.end());
    }
    changed_.notify_all();
}

bool ViewCache::contains(std::uint32_t view) const {
    std::lock_guard lock(mutex_);
    return entries_.count(view) != 0;
}

ViewCacheStats ViewCache::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

// Called with `view` marked in flight; clears the mark however the decode ends.
std::shared_ptr<const YuvFrame> ViewCache::decodeUnlocked(std::uint32_t view, bool byWorker) {
    std::shared_ptr<const YuvFrame> frame;
    try {
        std::lock_guard decoding(decodeMutex_);
        frame = std::make_shared<const YuvFrame>(decode_(view));
    } catch (...) {
        {
            std::lock_guard lock(mutex_);
            inFlight_.erase(view);
            stats_.decodeErrors += byWorker ? 1 : 0;
        }
        changed_.notify_all();
        if (byWorker) {
            return nullptr;
        }
        throw;
    }
    {
        std::lock_guard lock(mutex_);
        inFlight_.erase(view);
        ++stats_.decodes;
        stats_.prefetched += byWorker ? 1 : 0;
        stats_.decodedBytes += frameBytes(*frame);
        insertLocked(view, frame);
    }
    changed_.notify_all();
    return frame;
}

void ViewCache::insertLocked(std::uint32_t view, std::shared_ptr<const YuvFrame> frame) {
    const std::size_t bytes = frameBytes(*frame);
    if (bytes > budget_ || entries_.count(view)) {
        return;
    }
    while (stats_.residentBytes + bytes > budget_) {
        const std::uint32_t oldest = recency_.back();
        recency_.pop_back();
        stats_.residentBytes -= entries_[oldest].bytes;
        entries_.erase(oldest);
        ++stats_.evictions;
    }
    recency_.push_front(view);
    entries_[view] = Entry{std::move(frame), bytes, recency_.begin()};
    stats_.residentBytes += bytes;
    stats_.peakBytes = std::max(stats_.peakBytes, stats_.residentBytes);
}

void ViewCache::touchLocked(Entry& entry) {
    recency_.splice(recency_.begin(), recency_, entry.recency);
}

void ViewCache::workerLoop() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (stopping_) {
            return;
        }
        const std::uint32_t view = queue_.front();
        queue_.pop_front();
        if (entries_.count(view) || inFlight_.count(view)) {
            continue;
        }
        inFlight_.insert(view);
        lock.unlock();
        decodeUnlocked(view, true);
        lock.lock();
    }
}

PlaybackMemory playbackMemory(const StreamDescription& stream, std::uint32_t viewCount,
                              std::size_t cacheBudget, int viewsInFlight) {
    const std::size_t luma = std::size_t(stream.width) * std::size_t(stream.height);
    const std::size_t chroma =
        stream.chroma == ChromaFormat::Yuv444
            ? luma
            : std::size_t((stream.width + 1) / 2) * std::size_t((stream.height + 1) / 2);
    const std::size_t sample = stream.bitDepth > 8 ? 2 : 1;
    PlaybackMemory memory;
    memory.frameBytes = (luma + 2 * chroma) * sample;
    // Single-I keeps its one reference decoded; a GOP decoder keeps the previous picture; all-intra none.
    memory.referenceBytes = stream.scheme == Scheme::AllIntra ? 0 : memory.frameBytes;
    memory.inFlightBytes = std::size_t(std::max(viewsInFlight, 0)) * memory.frameBytes;
    memory.allDecodedBytes = std::size_t(viewCount) * memory.frameBytes;
    memory.cacheBudget = std::min(cacheBudget, memory.allDecodedBytes); // more is never used
    return memory;
}

} // namespace lf::codec
