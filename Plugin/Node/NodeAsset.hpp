#pragma once
// The GPU side of one light field asset, shared by every proxy instance that shows it: the views in one 2D
// array image, the per-cell focus maps (precomputed mode) in another, the grid and the focus range.
#include "Core/Grid.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Node/AssetSource.hpp"
#include "Render/FocusSettings.hpp"

#include <optional>
#include <string>

namespace lf::node {

struct AssetOptions {
    // Compute per-cell focus maps in memory (one render per cell) when the source stores none, so the
    // precomputed and hybrid focus modes can be used.
    bool computeCellMaps = false;
    FocusSettings cellMapSettings;   // for those maps; mapDivisor sets their size
    std::optional<FocusRange> range; // overrides the source's range (else automatic when it has none)
};

// Device memory of one asset, bytes.
struct AssetMemory {
    std::uint64_t views = 0;    // the resident views (all of them while the source has no view cache)
    std::uint64_t cellMaps = 0; // per-cell focus maps (a 1-texel placeholder when there are none)
    int viewsResident = 0;
    int viewCount = 0;
    std::uint64_t total() const { return views + cellMaps; }
};

class NodeAsset {
public:
    // Reads every view from `source` and uploads it through `context` (a hostless submission on the context's
    // queue: create assets outside the host's frame recording). Throws lf::Error naming the source.
    NodeAsset(gpu::Context& context, AssetSource& source, const AssetOptions& options = {});

    const GridMetadata& grid() const { return grid_; }
    const FocusRange& range() const { return range_; }
    const std::string& name() const { return name_; }
    bool hasCellMaps() const { return hasCellMaps_; }
    int cellMapWidth() const { return int(cellMaps_.width()); }
    int cellMapHeight() const { return int(cellMaps_.height()); }
    const gpu::Image& views() const { return views_; }
    const gpu::Image& cellMaps() const { return cellMaps_; }
    AssetMemory memory() const;

private:
    std::string name_;
    GridMetadata grid_;
    FocusRange range_;
    gpu::Image views_;
    gpu::Image cellMaps_;
    bool hasCellMaps_ = false;
};

} // namespace lf::node
