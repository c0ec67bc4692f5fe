#pragma once
// Decoded views for playback (DESIGN §4): a byte budget with least-recently-used eviction, and a worker
// thread that decodes ahead of the requests ("these views next"). Thread-safe: request() and prefetch()
// may be called from any thread. The decode function is called by one thread at a time (a ViewDecoder
// is not thread-safe), either the worker or a request that missed.
//
// Frames are shared: eviction drops the cache's reference, never a frame a caller still holds. The
// budget bounds the frames the cache keeps; a frame larger than the whole budget is returned but not
// kept.
#include "Codec/CodecTypes.hpp"

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <unordered_map>
#include <unordered_set>

namespace lf::codec {

// Decodes one view (grid view order); throws lf::Error on corrupt data.
using DecodeFunction = std::function<YuvFrame(std::uint32_t view)>;

struct ViewCacheStats {
    std::uint64_t hits = 0;       // request() served from the cache (or from a decode already in flight)
    std::uint64_t misses = 0;     // request() had to decode
    std::uint64_t decodes = 0;    // decode calls, worker and requests together
    std::uint64_t prefetched = 0; // decodes made by the worker
    std::uint64_t evictions = 0;
    std::uint64_t decodeErrors = 0; // worker decodes that threw (a request retries and reports the error)
    std::uint64_t decodedBytes = 0; // bytes produced by all decodes
    std::size_t residentBytes = 0;  // bytes the cache holds now
    std::size_t peakBytes = 0;      // most bytes the cache ever held
};

// The bytes a frame's planes occupy.
std::size_t frameBytes(const YuvFrame& frame);

class ViewCache {
public:
    ViewCache(DecodeFunction decode, std::size_t budgetBytes);
    ~ViewCache(); // stops the worker after its current decode; pending prefetches are dropped
    ViewCache(const ViewCache&) = delete;
    ViewCache& operator=(const ViewCache&) = delete;

    // The decoded view, from the cache or decoded now (waiting for the worker if it is decoding it).
    // Throws what the decode function throws.
    std::shared_ptr<const YuvFrame> request(std::uint32_t view);
    // Replaces the decode-ahead queue: the worker decodes these views, in order, unless cached.
    void prefetch(std::span<const std::uint32_t> views);
    // True when `view` is in the cache now (no decode, no LRU update).
    bool contains(std::uint32_t view) const;

    ViewCacheStats stats() const;
    std::size_t budget() const { return budget_; }

private:
    struct Entry {
        std::shared_ptr<const YuvFrame> frame;
        std::size_t bytes = 0;
        std::list<std::uint32_t>::iterator recency;
    };
    void workerLoop();
    std::shared_ptr<const YuvFrame> decodeUnlocked(std::uint32_t view, bool byWorker);
    void insertLocked(std::uint32_t view, std::shared_ptr<const YuvFrame> frame);
    void touchLocked(Entry& entry);

    DecodeFunction decode_;
    const std::size_t budget_;
    std::mutex decodeMutex_; // one decode at a time
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    std::unordered_map<std::uint32_t, Entry> entries_;
    std::list<std::uint32_t> recency_; // front = most recently used
    std::unordered_set<std::uint32_t> inFlight_;
    std::deque<std::uint32_t> queue_;
    ViewCacheStats stats_;
    bool stopping_ = false;
    std::thread worker_; // last: starts after everything it uses
};

// Playback memory (docs/asset-format.md, "Memory for playback"): what a player holds with a cache,
// against decoding every view up front.
struct PlaybackMemory {
    std::size_t frameBytes = 0;     // one decoded view
    std::size_t referenceBytes = 0; // the decoder's kept reference picture(s)
    std::size_t inFlightBytes = 0;  // views being decoded or held by the renderer
    std::size_t cacheBudget = 0;    // the budget, at most every view (a cache never holds more)
    std::size_t total() const { return referenceBytes + inFlightBytes + cacheBudget; }
    std::size_t allDecodedBytes = 0; // every view decoded
};

// `viewsInFlight`: frames outside the cache at once (the worker's decode plus the renderer's four views).
PlaybackMemory playbackMemory(const StreamDescription& stream, std::uint32_t viewCount,
                              std::size_t cacheBudget, int viewsInFlight = 5);

} // namespace lf::codec
