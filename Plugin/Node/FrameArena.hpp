#pragma once
// Everything one execute uses of its own: a buffer of the items' blocks (per item: its ProxyRays, PriorRays,
// FocusParams, CompositeParams and HistoryParams blocks, then its view -> slot table; the shaders read them
// as storage buffers), the descriptor arena every pass takes its sets from, the framebuffers over the host's
// views and references to the assets drawn. FrameArenas recycles them once the host's completed frame passes
// their frame, so steady frames allocate no device memory and no descriptor pool.
#include "Gpu/Buffer.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/RenderPass.hpp"
#include "Node/CompositePass/composite_params.h"
#include "Node/FocusPass/FocusPass.hpp"
#include "Node/NodeTypes.hpp"
#include "Node/PassTimestamps.hpp"
#include "colour_history.h"
#include "temporal_prior.h"

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace lf::node {

class NodeAsset;

// What a frame needs room for.
struct ArenaSize {
    std::size_t items = 1;         // instances × cameras
    int maxViews = 1;              // views of the largest grid (its slot table)
    std::uint32_t setsPerItem = 1; // descriptor sets one item takes, all passes together
    bool timestamps = false;       // NodeSettings::passTimestamps
};

// One item's blocks as the shaders read them.
struct ItemBlocks {
    shader::ProxyRays rays{};
    shader::PriorRays prior{};
    shader::FocusParams focus{};
    shader::CompositeParams composite{};
    shader::HistoryParams history{};
};

struct FrameArena {
    FrameArena(const gpu::Context& context, const ArenaSize& size);

    bool holds(const ArenaSize& size) const;
    void reset(); // for a new frame: every set and byte free
    // Appends the item's blocks and slot table (plan time; throws when the arena is full).
    ItemBuffers push(const ItemBlocks& blocks, std::span<const std::int32_t> slotTable);

    std::size_t items;
    gpu::Buffer uniforms;
    VkDeviceSize blockStride; // the largest block, aligned: each block of an item takes one
    VkDeviceSize tableStride; // slot table, aligned
    VkDeviceSize used = 0;
    gpu::DescriptorArena sets; // one pool of items × setsPerItem sets: a frame the arena holds needs no other
    std::vector<gpu::Framebuffer> framebuffers;
    std::vector<std::shared_ptr<const NodeAsset>> assets; // kept alive while the GPU reads them

    PassTimestamps timestamps; // NodeSettings::passTimestamps
    int itemsRecorded = 0;
    std::optional<PassTimes> times() const { return timestamps.times(itemsRecorded); }
};

class FrameArenas {
public:
    // An arena with room for `size`: a recycled one whose frame has completed, or a new one.
    std::unique_ptr<FrameArena> take(const gpu::Context& context, const ArenaSize& size,
                                     std::uint64_t completedFrame);
    // The frame recorded with `arena` (in flight until the host completes it).
    void submitted(std::uint64_t frame, std::unique_ptr<FrameArena> arena);
    // The pass times of `frame` while its arena is kept (it completed, and no later take() recycled it).
    std::optional<PassTimes> times(std::uint64_t frame) const;
    // An arena taken for a frame that was never recorded: free again at once.
    void giveBack(std::unique_ptr<FrameArena> arena);
    // Arenas hold sets of the passes' layouts: when a pass is rebuilt, every arena goes, those in flight to
    // `retire(frame, arena)`.
    template <typename Retire>
    void dropAll(Retire&& retire) {
        for (auto& [frame, arena] : inFlight_)
            retire(frame, std::move(arena));
        inFlight_.clear();
        free_.clear();
    }
    void clear() {
        inFlight_.clear();
        free_.clear();
    }

private:
    std::deque<std::pair<std::uint64_t, std::unique_ptr<FrameArena>>> inFlight_; // by frame
    std::vector<std::unique_ptr<FrameArena>> free_;
};

} // namespace lf::node
