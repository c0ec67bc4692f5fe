#include "Node/PassTimestamps.hpp"

#include "Core/Assert.hpp"

#include <cstdlib>
#include <string>

namespace lf::node {

PassTimestamps::PassTimestamps(const gpu::Context& context, std::size_t items, bool enabled) {
    if (enabled)
        queries_ = gpu::TimestampQueries(context, capacity(items));
}

void PassTimestamps::stamp(VkCommandBuffer cmd, PassKind kind) {
    if (!enabled())
        return;
    LF_ASSERT(stamps_.size() < queries_.count(), "PassTimestamps: more stamps than the frame has room for");
    if (stamps_.empty())
        queries_.reset(cmd);
    queries_.write(cmd, std::uint32_t(stamps_.size()));
    stamps_.push_back(kind);
}

std::optional<PassTimes> PassTimestamps::times(int items) const {
    if (stamps_.size() < 2 || !queries_.supported())
        return std::nullopt;
    PassTimes times;
    times.items = items;
    for (std::uint32_t i = 1; i < stamps_.size(); ++i) {
        const double ms = queries_.elapsedMs(i - 1, i).value_or(0.0);
        switch (stamps_[i]) {
        case PassKind::Upload:
            times.uploadMs += ms;
            break;
        case PassKind::Focus:
            times.focusMs += ms;
            break;
        case PassKind::FocusCoarse:
            times.focusMs += ms;
            times.coarseMs += ms;
            break;
        case PassKind::Prior:
            times.focusMs += ms;
            times.priorMs += ms;
            break;
        case PassKind::PriorFallback:
            times.focusMs += ms;
            times.priorMs += ms;
            times.fallbackMs += ms;
            break;
        case PassKind::Filter:
            times.filterMs += ms;
            break;
        case PassKind::Composite:
            times.compositeMs += ms;
            break;
        case PassKind::Start:
            break;
        }
    }
    return times;
}

bool passTimesRequestedByEnvironment() {
    const char* value = std::getenv("LF_NODE_PASS_TIMES");
    if (!value)
        return false;
    const std::string text = value;
    return text == "1" || text == "true" || text == "on";
}

} // namespace lf::node
