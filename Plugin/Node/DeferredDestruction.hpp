#pragma once
// Objects the GPU may still use, kept until the host reports that the frame that last used them finished.
// Keyed on the host's frame numbers (DESIGN §3): retire(frame, object), collect(completedFrame).
#include <cstdint>
#include <deque>
#include <memory>
#include <utility>

namespace lf::node {

class DeferredDestruction {
public:
    template <typename T>
    void retire(std::uint64_t frame, T&& object) {
        pending_.push_back({frame, std::make_shared<std::decay_t<T>>(std::forward<T>(object))});
    }
    // Destroys everything retired at a frame <= completedFrame.
    void collect(std::uint64_t completedFrame) {
        while (!pending_.empty() && pending_.front().frame <= completedFrame)
            pending_.pop_front();
    }
    void clear() { pending_.clear(); }
    std::size_t pending() const { return pending_.size(); }

private:
    struct Entry {
        std::uint64_t frame;
        std::shared_ptr<void> object;
    };
    std::deque<Entry> pending_; // frame numbers never decrease, so the oldest are at the front
};

} // namespace lf::node
