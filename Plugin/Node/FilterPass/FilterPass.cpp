#include "Node/FilterPass/FilterPass.hpp"

#include <algorithm>

namespace lf::node {

FilterPass::FilterPass(const gpu::Context& context) : filters_(context) {}

std::uint32_t FilterPass::setsPerItem(std::span<const MapFilter> chain) {
    return std::max<std::uint32_t>(1, std::uint32_t(chain.size()));
}

int FilterPass::resultIndex(std::span<const MapFilter> chain, bool filtered) {
    return filtered ? int(chain.size() % 2) : 0; // each filter moves the result to the other map
}

void FilterPass::record(VkCommandBuffer cmd, std::span<const MapFilter> chain, float guideSigma,
                        bool filtered, FocusItem& item, gpu::DescriptorArena& sets) const {
    if (filtered)
        filters_.record(cmd, chain, item.maps->maps, 0, item.mapWidth, item.mapHeight, sets,
                        {item.maps->guide.valid() ? &item.maps->guide : nullptr, guideSigma});
}

} // namespace lf::node
