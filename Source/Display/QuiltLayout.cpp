#include "Display/QuiltLayout.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace lf::display {

void validate(const QuiltLayout& layout) {
    if (layout.columns < 1 || layout.rows < 1)
        fail(Errc::InvalidArgument, "quilt layout ", layout.columns, "x", layout.rows,
             ": columns and rows must be at least 1");
    if (layout.viewCount() > kMaxQuiltViews)
        fail(Errc::InvalidArgument, "quilt layout ", layout.columns, "x", layout.rows, " has ",
             layout.viewCount(), " views; at most ", kMaxQuiltViews);
    if (layout.width > kMaxImageSide || layout.height > kMaxImageSide)
        fail(Errc::InvalidArgument, "quilt size ", layout.width, "x", layout.height, " is larger than ",
             kMaxImageSide, " px a side");
    if (layout.tileWidth() < 1 || layout.tileHeight() < 1)
        fail(Errc::InvalidArgument, "quilt size ", layout.width, "x", layout.height,
             " leaves no pixel per tile for ", layout.columns, "x", layout.rows, " tiles");
    if (!(layout.aspect > 0.0) || !std::isfinite(layout.aspect))
        fail(Errc::InvalidArgument, "quilt aspect ", layout.aspect, " must be a positive number");
}

QuiltLayout layoutForTiles(int columns, int rows, int tileWidth, int tileHeight) {
    QuiltLayout layout;
    layout.columns = columns;
    layout.rows = rows;
    layout.width = columns * tileWidth;
    layout.height = rows * tileHeight;
    layout.aspect = tileHeight > 0 ? double(tileWidth) / double(tileHeight) : 0.0;
    validate(layout);
    return layout;
}

TileRect tileRect(const QuiltLayout& layout, int index) {
    if (index < 0 || index >= layout.viewCount())
        fail(Errc::InvalidArgument, "quilt view ", index, " is outside the ", layout.viewCount(),
             " views of the layout");
    TileRect rect;
    rect.width = layout.tileWidth();
    rect.height = layout.tileHeight();
    const int column = index % layout.columns;
    const int rowFromBottom = index / layout.columns;
    rect.x = column * rect.width;
    // Rows go upward from the bottom edge; the remainder at the top is padding.
    rect.y = layout.height - (rowFromBottom + 1) * rect.height;
    return rect;
}

ImageRGBA8 assembleQuilt(const QuiltLayout& layout, std::span<const ImageRGBA8> tiles) {
    validate(layout);
    if (int(tiles.size()) != layout.viewCount())
        fail(Errc::InvalidArgument, "quilt of ", layout.columns, "x", layout.rows, " needs ",
             layout.viewCount(), " views, got ", tiles.size());
    ImageRGBA8 quilt(layout.width, layout.height);
    for (std::size_t i = 0; i < quilt.rgba.size(); i += 4) {
        quilt.rgba[i] = quilt.rgba[i + 1] = quilt.rgba[i + 2] = 0;
        quilt.rgba[i + 3] = 255;
    }
    for (int index = 0; index < layout.viewCount(); ++index) {
        const TileRect rect = tileRect(layout, index);
        const ImageRGBA8& tile = tiles[std::size_t(index)];
        if (tile.width != rect.width || tile.height != rect.height)
            fail(Errc::InvalidArgument, "quilt view ", index, " is ", tile.width, "x", tile.height,
                 " px, the tiles are ", rect.width, "x", rect.height);
        for (int y = 0; y < rect.height; ++y)
            std::memcpy(quilt.pixel(rect.x, rect.y + y), tile.pixel(0, y), std::size_t(rect.width) * 4);
    }
    return quilt;
}

ImageRGBA8 extractTile(const ImageRGBA8& quilt, const QuiltLayout& layout, int index) {
    if (quilt.width != layout.width || quilt.height != layout.height)
        fail(Errc::InvalidArgument, "quilt image is ", quilt.width, "x", quilt.height,
             " px, its layout says ", layout.width, "x", layout.height);
    const TileRect rect = tileRect(layout, index);
    ImageRGBA8 tile(rect.width, rect.height);
    for (int y = 0; y < rect.height; ++y)
        std::memcpy(tile.pixel(0, y), quilt.pixel(rect.x, rect.y + y), std::size_t(rect.width) * 4);
    return tile;
}

ImageRGBA8 evenSidedQuilt(const ImageRGBA8& quilt) {
    if (quilt.width % 2 == 0 && quilt.height % 2 == 0)
        return quilt;
    ImageRGBA8 padded(quilt.width + quilt.width % 2, quilt.height + quilt.height % 2);
    const int top = quilt.height % 2;
    for (int y = 0; y < quilt.height; ++y)
        std::copy_n(quilt.pixel(0, y), std::size_t(quilt.width) * 4, padded.pixel(0, y + top));
    return padded;
}

std::string quiltSuffix(const QuiltLayout& layout) {
    char aspect[32];
    std::snprintf(aspect, sizeof aspect, "%.6g", layout.aspect);
    return concat("_qs", layout.columns, "x", layout.rows, "a", aspect);
}

std::string quiltFileName(std::string_view stem, const QuiltLayout& layout, std::string_view extension) {
    return concat(stem, quiltSuffix(layout), extension);
}

namespace {

// Parses a whole number or decimal at `text`, advancing it; false when there is none.
template <class T>
bool readNumber(std::string_view& text, T& value) {
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end == text.data())
        return false;
    text.remove_prefix(std::size_t(end - text.data()));
    return true;
}

} // namespace

std::optional<QuiltNameInfo> parseQuiltFileName(std::string_view fileName) {
    if (const std::size_t slash = fileName.find_last_of("/\\"); slash != std::string_view::npos)
        fileName.remove_prefix(slash + 1);
    const std::size_t at = fileName.rfind("_qs");
    if (at == std::string_view::npos)
        return std::nullopt;
    std::string_view text = fileName.substr(at + 3);
    QuiltNameInfo info;
    if (!readNumber(text, info.columns) || text.empty() || text.front() != 'x')
        return std::nullopt;
    text.remove_prefix(1);
    if (!readNumber(text, info.rows) || text.empty() || text.front() != 'a')
        return std::nullopt;
    text.remove_prefix(1);
    // After the aspect only the extension may follow (the aspect's own decimal point is already read).
    if (!readNumber(text, info.aspect) || (!text.empty() && text.front() != '.'))
        return std::nullopt;
    if (info.columns < 1 || info.rows < 1 || !(info.aspect > 0.0) || !std::isfinite(info.aspect))
        return std::nullopt;
    return info;
}

} // namespace lf::display
