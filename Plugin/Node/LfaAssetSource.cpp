#include "Node/LfaAssetSource.hpp"

#include "Codec/YuvConversion.hpp"
#include "Core/Error.hpp"

namespace lf::node {

LfaAssetSource::LfaAssetSource(const std::filesystem::path& path, const LoadOptions& overrides,
                               std::size_t cacheBudgetBytes)
    : name_(path.string()) {
    views_ = std::make_unique<cook::LfaViews>(lfa::Reader::open(path));
    grid_ = views_->grid();
    if (overrides.fovX)
        grid_.fovX = *overrides.fovX;
    if (overrides.spacingX)
        grid_.spacingX = *overrides.spacingX;
    if (overrides.spacingY)
        grid_.spacingY = *overrides.spacingY;
    if (overrides.d0)
        grid_.d0 = *overrides.d0;
    if (overrides.focusRange)
        grid_.focusRange = overrides.focusRange;
    cook::LfaViews* views = views_.get();
    const int columns = grid_.columns;
    cache_ = std::make_unique<codec::ViewCache>(
        [views, columns](std::uint32_t view) {
            return views->decodeYuv(int(view) % columns, int(view) / columns);
        },
        cacheBudgetBytes);
}

LfaAssetSource::~LfaAssetSource() = default;

ImageRGBA8 LfaAssetSource::view(int column, int row) {
    if (column < 0 || row < 0 || column >= grid_.columns || row >= grid_.rows)
        fail(Errc::InvalidArgument, name_, ": no view (", column, ", ", row, ") in a grid of ", grid_.columns,
             " x ", grid_.rows);
    const std::shared_ptr<const codec::YuvFrame> frame =
        cache_->request(std::uint32_t(row * grid_.columns + column));
    const codec::StreamDescription& stream = views_->reader().metadata().stream;
    ImageRGBA8 rgba = codec::yuvToRgb(*frame, stream.matrix, stream.range);
    if (rgba.width != grid_.width || rgba.height != grid_.height)
        fail(Errc::BadAsset, name_, ": view (", column, ", ", row, ") decoded to ", rgba.width, " x ",
             rgba.height, " px, the metadata says ", grid_.width, " x ", grid_.height);
    return rgba;
}

void LfaAssetSource::prefetch(std::span<const int> views) {
    std::vector<std::uint32_t> indices;
    for (int v : views)
        if (v >= 0 && v < grid_.viewCount())
            indices.push_back(std::uint32_t(v));
    cache_->prefetch(indices);
}

std::optional<CellFocusMaps> LfaAssetSource::cellFocusMaps() {
    const lfa::Reader& reader = views_->reader();
    if (!reader.hasFocusMaps())
        return std::nullopt;
    CellFocusMaps maps;
    maps.width = reader.focusMapWidth();
    maps.height = reader.focusMapHeight();
    maps.divisor = maps.width > 0 ? std::max(1, grid_.width / maps.width) : 1;
    for (int r = 0; r + 1 < grid_.rows; ++r)
        for (int c = 0; c + 1 < grid_.columns; ++c)
            maps.maps.push_back(views_->focusMap(c, r));
    return maps;
}

} // namespace lf::node
