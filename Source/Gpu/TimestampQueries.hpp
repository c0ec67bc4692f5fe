#pragma once
// GPU timestamps: a query pool, recorded resets and writes, and durations in milliseconds. On a queue without
// timestamps (timestampValidBits == 0) every call is a no-op and elapsedMs() returns nullopt, so callers
// report "unsupported" instead of failing.
#include "Gpu/VulkanFunctions.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace lf::gpu {

class Context;

class TimestampQueries {
public:
    TimestampQueries() = default;
    TimestampQueries(const Context& context, std::uint32_t count);
    ~TimestampQueries();
    TimestampQueries(TimestampQueries&& other) noexcept;
    TimestampQueries& operator=(TimestampQueries&& other) noexcept;
    TimestampQueries(const TimestampQueries&) = delete;
    TimestampQueries& operator=(const TimestampQueries&) = delete;

    bool supported() const { return pool_ != VK_NULL_HANDLE; }
    std::uint32_t count() const { return count_; }

    // Record reset() before the first write() of the queries in each submission.
    void reset(VkCommandBuffer cmd);
    void write(VkCommandBuffer cmd, std::uint32_t index,
               VkPipelineStageFlagBits stage = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);

    // Raw ticks of queries [first, first + n), waiting for them; nullopt when unsupported. Only ask for
    // queries written by a submission that was made (waiting on a query never written would never return).
    std::optional<std::vector<std::uint64_t>> ticks(std::uint32_t first, std::uint32_t n) const;
    // Milliseconds between queries `begin` and `end` (>= 0, wrap-around of the valid bits handled).
    std::optional<double> elapsedMs(std::uint32_t begin, std::uint32_t end) const;

private:
    void release() noexcept;

    const Context* context_ = nullptr;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    std::uint32_t count_ = 0;
};

// Ticks between two raw timestamps of a counter with `validBits` bits, converted with `periodNs` per tick.
double timestampDeltaMs(std::uint64_t begin, std::uint64_t end, std::uint32_t validBits, float periodNs);

} // namespace lf::gpu
