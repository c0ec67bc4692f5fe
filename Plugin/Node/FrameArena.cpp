#include "Node/FrameArena.hpp"

#include "Core/Error.hpp"
#include "colour_history.h"
#include "node_shared.h"
#include "temporal_prior.h"

#include <algorithm>

namespace lf::node {

namespace {

VkDeviceSize roundUp(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

VkDeviceSize offsetAlignment(const gpu::Context& context) {
    return std::max(context.limits().minUniformBufferOffsetAlignment,
                    context.limits().minStorageBufferOffsetAlignment);
}

constexpr VkDeviceSize kBlocksPerItem = 5; // ItemBlocks

VkDeviceSize tableStrideFor(const gpu::Context& context, int maxViews) {
    return roundUp(VkDeviceSize(maxViews) * sizeof(std::int32_t), offsetAlignment(context));
}

} // namespace

FrameArena::FrameArena(const gpu::Context& context, const ArenaSize& size)
    : items(size.items),
      blockStride(
          roundUp(std::max({sizeof(shader::ProxyRays), sizeof(shader::PriorRays), sizeof(shader::FocusParams),
                            sizeof(shader::CompositeParams), sizeof(shader::HistoryParams)}),
                  offsetAlignment(context))),
      tableStride(tableStrideFor(context, size.maxViews)) {
    uniforms = gpu::Buffer(context, {(kBlocksPerItem * blockStride + tableStride) * items,
                                     VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                     gpu::MemoryKind::Upload, "lf::node frame uniforms"});
    sets = gpu::DescriptorArena(context, std::uint32_t(items) * size.setsPerItem, "lf::node frame sets");
    timestamps = PassTimestamps(context, items, size.timestamps);
}

bool FrameArena::holds(const ArenaSize& size) const {
    return items >= size.items && tableStride >= VkDeviceSize(size.maxViews) * sizeof(std::int32_t) &&
           sets.setsPerPool() >= std::uint32_t(size.items) * size.setsPerItem &&
           timestamps.enabled() == size.timestamps;
}

void FrameArena::reset() {
    used = 0;
    timestamps.reset();
    itemsRecorded = 0;
    sets.reset();
}

ItemBuffers FrameArena::push(const ItemBlocks& blocks, std::span<const std::int32_t> slotTable) {
    if (used + kBlocksPerItem * blockStride + tableStride > uniforms.size() ||
        slotTable.size_bytes() > tableStride)
        fail(Errc::Internal, "lf::node: frame arena full");
    ItemBuffers b;
    b.buffer = &uniforms;
    const auto put = [&](const auto& block) {
        const VkDeviceSize at = used;
        uniforms.write(std::as_bytes(std::span(&block, 1)), at);
        used += blockStride;
        return at;
    };
    b.raysOffset = put(blocks.rays);
    b.priorOffset = put(blocks.prior);
    b.focusParamsOffset = put(blocks.focus);
    b.compositeParamsOffset = put(blocks.composite);
    b.historyOffset = put(blocks.history);
    b.tableOffset = used;
    b.tableBytes = slotTable.size_bytes();
    uniforms.write(std::as_bytes(slotTable), used);
    used += tableStride;
    return b;
}

std::unique_ptr<FrameArena> FrameArenas::take(const gpu::Context& context, const ArenaSize& size,
                                              std::uint64_t completedFrame) {
    while (!inFlight_.empty() && inFlight_.front().first <= completedFrame) {
        std::unique_ptr<FrameArena> done = std::move(inFlight_.front().second);
        inFlight_.pop_front();
        done->framebuffers.clear(); // over the host's views of that frame
        done->assets.clear();
        free_.push_back(std::move(done));
    }
    for (auto it = free_.begin(); it != free_.end(); ++it) {
        if ((*it)->holds(size)) {
            std::unique_ptr<FrameArena> arena = std::move(*it);
            free_.erase(it);
            arena->reset();
            return arena;
        }
    }
    free_.clear(); // too small for this frame's instances: replaced
    return std::make_unique<FrameArena>(context, size);
}

void FrameArenas::submitted(std::uint64_t frame, std::unique_ptr<FrameArena> arena) {
    inFlight_.emplace_back(frame, std::move(arena));
}

std::optional<PassTimes> FrameArenas::times(std::uint64_t frame) const {
    for (auto it = inFlight_.rbegin(); it != inFlight_.rend(); ++it)
        if (it->first == frame)
            return it->second->times();
    return std::nullopt;
}

void FrameArenas::giveBack(std::unique_ptr<FrameArena> arena) {
    arena->framebuffers.clear();
    arena->assets.clear();
    free_.push_back(std::move(arena));
}

} // namespace lf::node
