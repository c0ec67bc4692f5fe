#include "Gpu/TimestampQueries.hpp"

#include "Core/Assert.hpp"
#include "Core/Error.hpp"
#include "Gpu/Check.hpp"
#include "Gpu/Context.hpp"

#include <utility>

namespace lf::gpu {

double timestampDeltaMs(std::uint64_t begin, std::uint64_t end, std::uint32_t validBits, float periodNs) {
    // Only the low validBits are meaningful; unsigned subtraction modulo 2^validBits handles a counter that
    // wrapped between the two writes.
    const std::uint64_t mask = validBits >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << validBits) - 1;
    const std::uint64_t delta = ((end & mask) - (begin & mask)) & mask;
    return static_cast<double>(delta) * static_cast<double>(periodNs) * 1e-6;
}

TimestampQueries::TimestampQueries(const Context& context, std::uint32_t count)
    : context_(&context), count_(count) {
    LF_ASSERT(count > 0, "TimestampQueries: count must be > 0");
    if (!context.timestampsSupported()) {
        context.log(LogLevel::Info,
                    concat("GPU timestamps unsupported on ", context.deviceName(), "'s queue"));
        return;
    }
    VkQueryPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = count;
    check(context.vk().vkCreateQueryPool(context.device(), &info, nullptr, &pool_), "vkCreateQueryPool");
}

TimestampQueries::~TimestampQueries() {
    release();
}

TimestampQueries::TimestampQueries(TimestampQueries&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)), pool_(std::exchange(other.pool_, VK_NULL_HANDLE)),
      count_(std::exchange(other.count_, 0)) {}

TimestampQueries& TimestampQueries::operator=(TimestampQueries&& other) noexcept {
    if (this != &other) {
        release();
        context_ = std::exchange(other.context_, nullptr);
        pool_ = std::exchange(other.pool_, VK_NULL_HANDLE);
        count_ = std::exchange(other.count_, 0);
    }
    return *this;
}

void TimestampQueries::release() noexcept {
    if (context_ && pool_ != VK_NULL_HANDLE)
        context_->vk().vkDestroyQueryPool(context_->device(), pool_, nullptr);
    pool_ = VK_NULL_HANDLE;
}

void TimestampQueries::reset(VkCommandBuffer cmd) {
    if (supported())
        context_->vk().vkCmdResetQueryPool(cmd, pool_, 0, count_);
}

void TimestampQueries::write(VkCommandBuffer cmd, std::uint32_t index, VkPipelineStageFlagBits stage) {
    LF_ASSERT(index < count_, "TimestampQueries::write: query ", index, " of ", count_);
    if (supported())
        context_->vk().vkCmdWriteTimestamp(cmd, stage, pool_, index);
}

std::optional<std::vector<std::uint64_t>> TimestampQueries::ticks(std::uint32_t first,
                                                                  std::uint32_t n) const {
    LF_ASSERT(first < count_ && n <= count_ - first, "TimestampQueries::ticks: queries ", first, "..",
              first + n, " of ", count_);
    if (!supported())
        return std::nullopt;
    std::vector<std::uint64_t> values(n);
    check(context_->vk().vkGetQueryPoolResults(
              context_->device(), pool_, first, n, values.size() * sizeof(std::uint64_t), values.data(),
              sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults");
    return values;
}

std::optional<double> TimestampQueries::elapsedMs(std::uint32_t begin, std::uint32_t end) const {
    const auto first = ticks(begin, 1);
    const auto last = ticks(end, 1);
    if (!first || !last)
        return std::nullopt;
    return timestampDeltaMs((*first)[0], (*last)[0], context_->timestampValidBits(),
                            context_->timestampPeriodNs());
}

} // namespace lf::gpu
