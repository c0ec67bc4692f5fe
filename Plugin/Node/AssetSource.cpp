#include "Node/AssetSource.hpp"

#include "Asset/FolderViewDepth.hpp"
#include "Asset/LightFieldLoader.hpp"
#include "Core/Error.hpp"

#include <utility>

namespace lf::node {

LightFieldSource::LightFieldSource(LightField lightField, std::string name,
                                   std::optional<ViewDisparityMaps> viewDisparity)
    : lightField_(std::move(lightField)), name_(std::move(name)), viewDisparity_(std::move(viewDisparity)) {
    if (lightField_.views.size() != std::size_t(lightField_.grid.viewCount()))
        fail(Errc::BadAsset, name_, ": ", lightField_.views.size(), " views for a grid of ",
             lightField_.grid.columns, " x ", lightField_.grid.rows);
}

ImageRGBA8 LightFieldSource::view(int column, int row) {
    const GridMetadata& g = lightField_.grid;
    if (column < 0 || row < 0 || column >= g.columns || row >= g.rows)
        fail(Errc::InvalidArgument, name_, ": no view (", column, ", ", row, ") in a grid of ", g.columns,
             " x ", g.rows);
    return lightField_.view(column, row);
}

LightFieldSource loadFolderSource(const std::filesystem::path& folder, const LoadOptions& options) {
    LightField lightField = loadLightField(folder, options);
    std::optional<ViewDisparityMaps> disparity = readFolderViewDisparity(folder, lightField.grid);
    return LightFieldSource(std::move(lightField), folder.string(), std::move(disparity));
}

void validateNodeGrid(const GridMetadata& grid, const std::string& sourceName) {
    if (grid.columns < 2 || grid.rows < 2)
        fail(Errc::BadAsset, sourceName, ": a grid of ", grid.columns, " x ", grid.rows,
             " views has no cell of four views");
    if (grid.width <= 0 || grid.height <= 0)
        fail(Errc::BadAsset, sourceName, ": view size ", grid.width, " x ", grid.height, " is empty");
    if (!(grid.fovX > 0.0) || grid.fovX >= 3.1)
        fail(Errc::BadAsset, sourceName,
             ": the node needs the capture field of view (fovX, radians in (0, 3.1)), got ", grid.fovX);
    if (!(grid.spacingX > 0.0) || !(grid.spacingY > 0.0))
        fail(Errc::BadAsset, sourceName, ": camera spacing must be positive, got ", grid.spacingX, " x ",
             grid.spacingY);
}

} // namespace lf::node
