// The view cache with a fake decode function: LRU order, the budget, decode-ahead, errors, shutdown.
#include "Codec/ViewCache.hpp"
#include "Core/Error.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace lf::codec {
namespace {

// A fake decoder: an 8-bit 4:2:0 frame of `side` x `side` whose first luma byte is the view, and a log
// of the views decoded in order.
struct FakeDecoder {
    int side = 8;
    std::chrono::milliseconds delay{0};
    std::mutex mutex;
    std::vector<std::uint32_t> decoded;
    std::atomic<int> concurrent{0};
    std::atomic<int> maxConcurrent{0};

    DecodeFunction function() {
        return [this](std::uint32_t view) {
            const int now = ++concurrent;
            maxConcurrent = std::max(maxConcurrent.load(), now);
            std::this_thread::sleep_for(delay);
            if (view == 666) {
                --concurrent;
                fail(Errc::BadAsset, "view 666 is corrupt");
            }
            YuvFrame frame;
            frame.width = frame.height = side;
            frame.planes8[0].assign(std::size_t(side * side), std::uint8_t(view));
            frame.planes8[1].assign(std::size_t(side * side / 4), 128);
            frame.planes8[2].assign(std::size_t(side * side / 4), 128);
            {
                std::lock_guard lock(mutex);
                decoded.push_back(view);
            }
            --concurrent;
            return frame;
        };
    }
    std::size_t frameSize() const { return std::size_t(side * side * 3 / 2); }
};

// Waits (bounded) until `condition` holds; the worker runs on its own time.
template <typename Condition>
bool eventually(Condition condition) {
    for (int i = 0; i < 2000 && !condition(); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return condition();
}

} // namespace

TEST_CASE("view cache evicts the least recently used view", "[viewcache]") {
    FakeDecoder decoder;
    ViewCache cache(decoder.function(), 3 * decoder.frameSize());
    CHECK(cache.request(0)->planes8[0][0] == 0);
    cache.request(1);
    cache.request(2);
    cache.request(0); // 0 is now the most recent; 1 the least
    cache.request(3); // evicts 1
    CHECK(cache.contains(0));
    CHECK_FALSE(cache.contains(1));
    CHECK(cache.contains(2));
    CHECK(cache.contains(3));
    const ViewCacheStats stats = cache.stats();
    CHECK(stats.hits == 1);
    CHECK(stats.misses == 4);
    CHECK(stats.evictions == 1);
    CHECK(stats.decodedBytes == 4 * decoder.frameSize());
    CHECK(stats.residentBytes == 3 * decoder.frameSize());
}

TEST_CASE("view cache never holds more than its budget", "[viewcache]") {
    FakeDecoder decoder;
    const std::size_t budget = 5 * decoder.frameSize() + decoder.frameSize() / 2; // 5.5 frames
    ViewCache cache(decoder.function(), budget);
    std::vector<std::uint32_t> ahead;
    for (std::uint32_t view = 0; view < 40; ++view) {
        ahead.push_back((view * 7) % 40);
    }
    cache.prefetch(ahead);
    for (std::uint32_t view = 0; view < 40; ++view) {
        CHECK(cache.request(view)->planes8[0][0] == view);
        CHECK(cache.stats().residentBytes <= budget);
    }
    CHECK(cache.stats().peakBytes <= budget);
    CHECK(cache.stats().peakBytes == 5 * decoder.frameSize());
    CHECK(decoder.maxConcurrent == 1); // the decode function is never called from two threads at once

    // A frame larger than the budget is returned, not kept.
    ViewCache tiny(decoder.function(), decoder.frameSize() - 1);
    CHECK(tiny.request(5)->planes8[0][0] == 5);
    CHECK_FALSE(tiny.contains(5));
    CHECK(tiny.stats().peakBytes == 0);
}

TEST_CASE("view cache prefetch turns later requests into hits", "[viewcache]") {
    FakeDecoder decoder;
    ViewCache cache(decoder.function(), 16 * decoder.frameSize());
    const std::vector<std::uint32_t> next = {4, 5, 6};
    cache.prefetch(next);
    REQUIRE(eventually([&] { return cache.stats().prefetched == 3; }));
    for (std::uint32_t view : next) {
        CHECK(cache.request(view)->planes8[0][0] == view);
    }
    CHECK(cache.stats().hits == 3);
    CHECK(cache.stats().misses == 0);
    CHECK(decoder.decoded == next); // in the order asked for
}

TEST_CASE("view cache request waits for the worker's decode instead of decoding twice", "[viewcache]") {
    FakeDecoder decoder;
    decoder.delay = std::chrono::milliseconds(50);
    ViewCache cache(decoder.function(), 16 * decoder.frameSize());
    const std::vector<std::uint32_t> next = {9};
    cache.prefetch(next);
    std::this_thread::sleep_for(std::chrono::milliseconds(10)); // the worker has started decoding 9
    CHECK(cache.request(9)->planes8[0][0] == 9);
    CHECK(decoder.decoded.size() == 1);
}

TEST_CASE("view cache reports decode errors to the requester and keeps working", "[viewcache]") {
    FakeDecoder decoder;
    ViewCache cache(decoder.function(), 4 * decoder.frameSize());
    const std::vector<std::uint32_t> next = {666, 1};
    cache.prefetch(next);
    REQUIRE(eventually([&] { return cache.contains(1); }));
    CHECK(cache.stats().decodeErrors == 1);
    CHECK_THROWS_WITH(cache.request(666), Catch::Contains("view 666 is corrupt"));
    CHECK(cache.request(1)->planes8[0][0] == 1);
}

TEST_CASE("view cache shuts down cleanly with prefetches pending", "[viewcache]") {
    FakeDecoder decoder;
    decoder.delay = std::chrono::milliseconds(5);
    std::vector<std::uint32_t> many(200);
    for (std::uint32_t i = 0; i < many.size(); ++i) {
        many[i] = i;
    }
    {
        ViewCache cache(decoder.function(), 8 * decoder.frameSize());
        cache.prefetch(many);
        std::this_thread::sleep_for(std::chrono::milliseconds(12));
    } // the destructor drops the queue and joins after the current decode
    CHECK(decoder.decoded.size() < many.size());
    CHECK(decoder.concurrent == 0);
}

TEST_CASE("view cache is safe under concurrent requests", "[viewcache]") {
    FakeDecoder decoder;
    ViewCache cache(decoder.function(), 6 * decoder.frameSize());
    std::atomic<int> wrong{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            for (std::uint32_t i = 0; i < 200; ++i) {
                const std::uint32_t view = (i * 13 + std::uint32_t(t) * 5) % 20;
                if (cache.request(view)->planes8[0][0] != view) {
                    ++wrong;
                }
                if (i % 17 == 0) {
                    const std::vector<std::uint32_t> next = {(view + 1) % 20, (view + 2) % 20};
                    cache.prefetch(next);
                }
            }
        });
    }
    for (std::thread& thread : threads) {
        thread.join();
    }
    CHECK(wrong == 0);
    CHECK(cache.stats().peakBytes <= cache.budget());
    CHECK(decoder.maxConcurrent == 1);
}

TEST_CASE("playback memory: reference + in flight + budget against every view decoded", "[viewcache]") {
    StreamDescription stream;
    stream.width = 512;
    stream.height = 512;
    stream.scheme = Scheme::SingleI;
    const PlaybackMemory memory = playbackMemory(stream, 17 * 17, 32u << 20, 5);
    CHECK(memory.frameBytes == 512 * 512 * 3 / 2);
    CHECK(memory.referenceBytes == memory.frameBytes);
    CHECK(memory.inFlightBytes == 5 * memory.frameBytes);
    CHECK(memory.total() == 6 * memory.frameBytes + (32u << 20));
    CHECK(memory.allDecodedBytes == 289 * memory.frameBytes);
    CHECK(memory.total() < memory.allDecodedBytes / 2);
}

} // namespace lf::codec
