#include "Node/CellFocusMaps.hpp"

#include "Core/Error.hpp"
#include "Render/GpuRenderer.hpp"

#include <cmath>

namespace lf::node {

CellFocusMaps computeCellFocusMaps(GpuRenderer& renderer, const GridMetadata& grid,
                                   const FocusSettings& settings) {
    CellFocusMaps result;
    result.divisor = settings.mapDivisor;
    for (int r = 0; r + 1 < grid.rows; ++r) {
        for (int c = 0; c + 1 < grid.columns; ++c) {
            RenderResult render = renderer.render({float(c) + 0.5f, float(r) + 0.5f}, settings);
            result.width = render.focusMap.width;
            result.height = render.focusMap.height;
            result.maps.push_back(std::move(render.focusMap));
        }
    }
    return result;
}

void validateCellFocusMaps(const CellFocusMaps& maps, const GridMetadata& grid,
                           const std::string& sourceName) {
    const std::size_t cells = std::size_t(grid.columns - 1) * std::size_t(grid.rows - 1);
    if (maps.maps.size() != cells)
        fail(Errc::BadAsset, sourceName, ": ", maps.maps.size(), " cell focus maps for ", cells,
             " grid cells");
    if (maps.width <= 0 || maps.height <= 0 || maps.width > grid.width || maps.height > grid.height)
        fail(Errc::BadAsset, sourceName, ": cell focus maps of ", maps.width, " x ", maps.height,
             " px for views of ", grid.width, " x ", grid.height);
    for (std::size_t i = 0; i < maps.maps.size(); ++i) {
        const ImageF& map = maps.maps[i];
        if (map.width != maps.width || map.height != maps.height || map.channels != 1)
            fail(Errc::BadAsset, sourceName, ": cell focus map ", i, " is ", map.width, " x ", map.height,
                 " x ", map.channels, ", expected ", maps.width, " x ", maps.height, " x 1");
        for (float value : map.data)
            if (!std::isfinite(value))
                fail(Errc::BadAsset, sourceName, ": cell focus map ", i, " holds a value that is not finite");
    }
}

} // namespace lf::node
