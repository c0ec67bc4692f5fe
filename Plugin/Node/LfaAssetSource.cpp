#include "Node/LfaAssetSource.hpp"

#include "Codec/YuvConversion.hpp"
#include "Cook/ViewDisparityCoding.hpp"
#include "Core/Error.hpp"

#include <chrono>

namespace lf::node {

namespace {

// Disparity of the stored grid's units in `to`'s: the same depth z = Δx·fx / (d + d0) under the other
// spacing, field of view or d0 (an identity when nothing was overridden).
void convertDisparity(ViewDisparityMaps& maps, const GridMetadata& from, const GridMetadata& to) {
    const double scale = (to.spacingX * to.focalLengthX()) / (from.spacingX * from.focalLengthX());
    if (scale == 1.0 && to.d0 == from.d0) {
        return;
    }
    for (ImageF& map : maps.maps) {
        for (float& d : map.data) {
            d = float((double(d) + from.d0) * scale - to.d0);
        }
    }
}

} // namespace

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

std::optional<ViewDisparityMaps> LfaAssetSource::viewDisparityMaps() {
    // Decoded at the first ask, not when the file opens: a node with the per-view focus off never asks
    // (LightFieldNode::createAsset), and so skips the decode and its float maps.
    if (!viewDisparity_ && views_->reader().hasViewDisparity()) {
        const auto start = std::chrono::steady_clock::now();
        ViewDisparityMaps maps = cook::decodeViewDisparity(views_->reader());
        if (views_->grid().focalLengthX() > 0.0 && grid_.focalLengthX() > 0.0) {
            convertDisparity(maps, views_->grid(), grid_);
        }
        viewDisparityLoad_.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        viewDisparityLoad_.bytes = 0;
        for (const ImageF& map : maps.maps) {
            viewDisparityLoad_.bytes += map.data.size() * sizeof(float);
        }
        viewDisparity_ = std::move(maps);
    }
    return viewDisparity_;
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
