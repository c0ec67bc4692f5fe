#pragma once
// Each grid view's own disparity: what view (c, r) saw at each of its pixels. Rendered captures have it
// exactly (`lightfield capture`'s depth); real captures have none. The node uses it, where an asset carries
// it, to choose which surface a ray meets (docs/node.md); folders and `.lfa` files carry it
// (docs/datasets.md, docs/asset-format.md).
#include "Core/Image.hpp"

#include <vector>

namespace lf {

// In the grid's units (px per column step, d = Δx·fx / z − d0: GridMetadata::disparityFromDepth), at native
// size / divisor, map pixel (x, y) sampling the view at ((x + ½)·divisor, (y + ½)·divisor); −d0 (infinitely
// far) where the view saw no geometry.
struct ViewDisparityMaps {
    int width = 0;
    int height = 0;
    int divisor = 1;
    std::vector<ImageF> maps; // S·T, index r·S + c, one channel each
};

} // namespace lf
