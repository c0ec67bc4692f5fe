#pragma once
// Per-grid-cell focus maps computed with the renderer at each cell centre: what `lightfield cook
// --focus-maps` stores in a `.lfa`, computed in memory for sources that have none.
#include "Node/AssetSource.hpp"
#include "Render/FocusSettings.hpp"

namespace lf {
class GpuRenderer;
}

namespace lf::node {

// One render per cell at (c + ½, r + ½) with `settings` (settings.mapDivisor sets the maps' size).
CellFocusMaps computeCellFocusMaps(GpuRenderer& renderer, const GridMetadata& grid,
                                   const FocusSettings& settings);

// Throws lf::Error naming the source when the maps do not fit the grid (count, size, channels, values).
void validateCellFocusMaps(const CellFocusMaps& maps, const GridMetadata& grid,
                           const std::string& sourceName);

} // namespace lf::node
