#pragma once
// GPU timestamps between the node's passes, one set per frame in flight (NodeSettings::passTimestamps, or
// LF_NODE_PASS_TIMES=1 in the environment of the samples and tools). Each stamp closes the time since the
// previous one and names the pass it belongs to; the times are read once the host has completed the frame
// (LightFieldNode::passTimes). Off, nothing is recorded. docs/node.md, "Pass timestamps".
#include "Gpu/TimestampQueries.hpp"
#include "Node/NodeTypes.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace lf::node {

// Which pass the time up to a stamp belongs to.
enum class PassKind { Start, Upload, Focus, FocusCoarse, Prior, PriorFallback, Filter, Composite };

class PassTimestamps {
public:
    PassTimestamps() = default;
    // Room for a frame of `items` instances x cameras; `enabled` false: every call is a no-op.
    PassTimestamps(const gpu::Context& context, std::size_t items, bool enabled);

    bool enabled() const { return queries_.count() > 0; }
    // Records the next stamp (outside a render pass).
    void stamp(VkCommandBuffer cmd, PassKind kind);
    void reset() { stamps_.clear(); }
    // The times between the stamps written, once the frame completed; nullopt when off or unsupported.
    std::optional<PassTimes> times(int items) const;

    // Stamps a frame of `items` writes at most: start, uploads, then per item up to two focus dispatches and
    // its filters, and a composite per camera (<= items).
    static std::uint32_t capacity(std::size_t items) { return std::uint32_t(2 + 4 * items); }

private:
    gpu::TimestampQueries queries_;
    std::vector<PassKind> stamps_; // what each written query closes
};

// The environment's LF_NODE_PASS_TIMES (1/true: on), for hosts that let a user ask for the times without
// code (the scene host, the scene evaluation).
bool passTimesRequestedByEnvironment();

} // namespace lf::node
