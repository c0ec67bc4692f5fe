#include "Node/ViewDisparityMaps.hpp"

#include "Core/Error.hpp"

#include <cmath>

namespace lf::node {

namespace {

bool fits(int size, int native, int divisor) {
    return size == native / divisor || size == (native + divisor - 1) / divisor;
}

} // namespace

void validateViewDisparityMaps(const ViewDisparityMaps& maps, const GridMetadata& grid,
                               const std::string& sourceName) {
    if (maps.maps.size() != std::size_t(grid.viewCount()))
        fail(Errc::BadAsset, sourceName, ": ", maps.maps.size(), " per-view disparity maps for ",
             grid.viewCount(), " views");
    if (maps.divisor < 1 || maps.divisor > grid.width || maps.divisor > grid.height)
        fail(Errc::BadAsset, sourceName, ": per-view disparity divisor ", maps.divisor, " for views of ",
             grid.width, " x ", grid.height);
    if (maps.width <= 0 || maps.height <= 0 || !fits(maps.width, grid.width, maps.divisor) ||
        !fits(maps.height, grid.height, maps.divisor))
        fail(Errc::BadAsset, sourceName, ": per-view disparity maps of ", maps.width, " x ", maps.height,
             " px at divisor ", maps.divisor, " for views of ", grid.width, " x ", grid.height);
    for (std::size_t i = 0; i < maps.maps.size(); ++i) {
        const ImageF& map = maps.maps[i];
        if (map.width != maps.width || map.height != maps.height || map.channels != 1)
            fail(Errc::BadAsset, sourceName, ": per-view disparity map ", i, " (view ", int(i) % grid.columns,
                 ", ", int(i) / grid.columns, ") is ", map.width, " x ", map.height, " x ", map.channels,
                 ", expected ", maps.width, " x ", maps.height, " x 1");
        for (float value : map.data)
            if (!std::isfinite(value))
                fail(Errc::BadAsset, sourceName, ": per-view disparity map ", i, " (view ",
                     int(i) % grid.columns, ", ", int(i) / grid.columns,
                     ") holds a value that is not finite");
    }
}

} // namespace lf::node
