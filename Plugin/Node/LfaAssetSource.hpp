#pragma once
// A cooked `.lfa` as a node asset source: views decoded on request through the codec's view cache (a byte
// budget, least recently used out, a worker decoding ahead of the camera), and the per-cell focus maps
// `lightfield cook --focus-maps` stored, for the precomputed and hybrid focus modes, and each view's own
// disparity where the cook stored it (decoded once, at the first ask: NodeAsset asks only for a node that
// uses it).
#include "Asset/LightFieldLoader.hpp"
#include "Codec/ViewCache.hpp"
#include "Cook/LfaLightField.hpp"
#include "Node/AssetSource.hpp"

#include <cstddef>
#include <filesystem>
#include <memory>

namespace lf::node {

class LfaAssetSource final : public AssetSource {
public:
    // Opens and validates the file (lf::Error naming it and the field otherwise). `overrides` replace the
    // stored field of view, spacing and d0 (the node needs a field of view and d + d0 > 0 over the range).
    explicit LfaAssetSource(const std::filesystem::path& path, const LoadOptions& overrides = {},
                            std::size_t cacheBudgetBytes = std::size_t(256) << 20);
    ~LfaAssetSource() override;

    const GridMetadata& grid() const override { return grid_; }
    ImageRGBA8 view(int column, int row) override;
    void prefetch(std::span<const int> views) override;
    std::optional<CellFocusMaps> cellFocusMaps() override;
    // The views' own disparity, in this source's grid units (the overridden spacing, field of view and d0
    // where given), within the coding's tolerance of the cook's input (docs/asset-format.md). Decoded at the
    // first call (lf::Error naming the file for a corrupt section), kept for later ones.
    std::optional<ViewDisparityMaps> viewDisparityMaps() override;
    std::string name() const override { return name_; }

    codec::ViewCacheStats cacheStats() const { return cache_->stats(); }
    // What decoding the view disparity cost: wall time and the maps' bytes (0 without, or not asked for yet).
    struct ViewDisparityLoad {
        double seconds = 0.0;
        std::size_t bytes = 0;
    };
    ViewDisparityLoad viewDisparityLoad() const { return viewDisparityLoad_; }

private:
    std::string name_;
    GridMetadata grid_;
    std::unique_ptr<cook::LfaViews> views_;
    std::optional<ViewDisparityMaps> viewDisparity_;
    ViewDisparityLoad viewDisparityLoad_;
    std::unique_ptr<codec::ViewCache> cache_; // declared last: its worker stops before views_ goes
};

} // namespace lf::node
