#pragma once
// Checking an asset source's per-view disparity (AssetSource::viewDisparityMaps) before the node uploads it.
#include "Core/Grid.hpp"
#include "Core/ViewDisparity.hpp"

#include <string>

namespace lf::node {

// Throws lf::Error naming the source when the maps do not fit the grid: one per view, each width x height x 1
// with width = ⌈W / divisor⌉ or ⌊W / divisor⌋ (and so for the height), divisor >= 1, every value finite.
void validateViewDisparityMaps(const ViewDisparityMaps& maps, const GridMetadata& grid,
                               const std::string& sourceName);

} // namespace lf::node
