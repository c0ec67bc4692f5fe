#pragma once
// Where a node asset gets its views and (optionally) its precomputed focus maps. A light field folder or an
// in-memory light field is one source; a cooked `.lfa` with its view cache is another (it decodes a view when
// asked and hands over the focus maps `lightfield cook --focus-maps` stored). The node only asks for views
// by grid position, so either plugs in.
#include "Asset/LightFieldLoader.hpp"
#include "Core/Grid.hpp"
#include "Core/Image.hpp"
#include "Core/ViewDisparity.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lf::node {

// One focus map per grid cell (cell (c, r) between views c..c+1 and r..r+1, index r·(S−1) + c), each the
// map of the novel view at the cell centre (c + ½, r + ½), in disparity px, at native size / divisor.
struct CellFocusMaps {
    int width = 0;
    int height = 0;
    int divisor = 1;
    std::vector<ImageF> maps; // (S − 1)·(T − 1), one channel each
};

class AssetSource {
public:
    virtual ~AssetSource() = default;
    virtual const GridMetadata& grid() const = 0;
    // The view at (column, row), decoded on request.
    virtual ImageRGBA8 view(int column, int row) = 0;
    // The views the node expects to need next (grid view indices, most likely first): a source that decodes
    // (a `.lfa` view cache) starts decoding them ahead. Sources that hold every view ignore it.
    virtual void prefetch(std::span<const int> views) { (void)views; }
    // Focus maps stored with the asset, if any.
    virtual std::optional<CellFocusMaps> cellFocusMaps() { return std::nullopt; }
    // Per-view disparity stored with the asset (`lightfield cook` from a capture with depth), if any.
    virtual std::optional<ViewDisparityMaps> viewDisparityMaps() { return std::nullopt; }
    // For messages: the file or folder, or "in-memory light field".
    virtual std::string name() const = 0;
};

// A light field already in memory (synthetic scenes, tests, a folder loaded by the caller), with each view's
// own disparity where the caller has it (a folder's depth/, Asset/FolderViewDepth.hpp).
class LightFieldSource final : public AssetSource {
public:
    explicit LightFieldSource(LightField lightField, std::string name = "in-memory light field",
                              std::optional<ViewDisparityMaps> viewDisparity = std::nullopt);
    const GridMetadata& grid() const override { return lightField_.grid; }
    ImageRGBA8 view(int column, int row) override;
    std::optional<ViewDisparityMaps> viewDisparityMaps() override { return viewDisparity_; }
    std::string name() const override { return name_; }
    const LightField& lightField() const { return lightField_; }

private:
    LightField lightField_;
    std::string name_;
    std::optional<ViewDisparityMaps> viewDisparity_;
};

// A light field folder (any naming Asset/LightFieldLoader reads), with its views' depth where the folder has
// depth/{row}_{col}.pfm (docs/datasets.md "Per-view depth"). Throws lf::Error naming the folder or file.
LightFieldSource loadFolderSource(const std::filesystem::path& folder, const LoadOptions& options = {});

// Checks a grid can be drawn by the node: a cell of four views, a known field of view, and names the field
// that is wrong ("<source>: the node needs the capture field of view (fovX) ...").
void validateNodeGrid(const GridMetadata& grid, const std::string& sourceName);

} // namespace lf::node
