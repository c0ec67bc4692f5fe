#pragma once
// Quilts in the Looking Glass convention (DESIGN §7): the N views of a multi-view display tiled in one
// image of C columns x R rows. Tile 0 is the bottom-left tile and shows the leftmost view; tiles fill each
// row left to right and rows go upward. Each tile is floor(quiltW / C) x floor(quiltH / R) px; the unused
// right and top remainder is padding. Inside a tile the view is stored upright (its rows top to bottom, like
// every image of the project). A quilt file is named `<stem>_qs{C}x{R}a{aspect}.<ext>`, aspect = a view's
// width / height.
#include "Core/Image.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace lf::display {

// The most views a quilt may hold: the node renders up to 100 cameras in one frame (issue 14).
inline constexpr int kMaxQuiltViews = 100;

struct QuiltLayout {
    int columns = 0; // C
    int rows = 0;    // R
    int width = 0;   // quilt px
    int height = 0;
    // A view's width / height as the display shows it. Normally the tile's own aspect; a preset states the
    // device's (e.g. 0.75 for Portrait, whose 420 x 560 tiles have exactly that aspect).
    double aspect = 1.0;

    int viewCount() const { return columns * rows; }
    int tileWidth() const { return columns > 0 ? width / columns : 0; }
    int tileHeight() const { return rows > 0 ? height / rows : 0; }
};

// A tile's pixel rectangle in the quilt image (rows top to bottom): [x, x + width) x [y, y + height).
struct TileRect {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

// Throws lf::Error naming the field when the layout is unusable: columns or rows < 1, more than
// kMaxQuiltViews views, a tile smaller than 1 x 1, a quilt side above kMaxImageSide, aspect not positive.
void validate(const QuiltLayout& layout);

// A layout of C x R tiles of tileWidth x tileHeight (no padding), aspect = tileWidth / tileHeight.
QuiltLayout layoutForTiles(int columns, int rows, int tileWidth, int tileHeight);

// Where view `index` (0 = leftmost) lies: tile (index % C, index / C) counted from the bottom-left.
TileRect tileRect(const QuiltLayout& layout, int index);

// A quilt of `tiles` (tile-sized, in view order, exactly layout.viewCount() of them); padding is black.
ImageRGBA8 assembleQuilt(const QuiltLayout& layout, std::span<const ImageRGBA8> tiles);
// View `index` of a quilt image of the layout's size.
ImageRGBA8 extractTile(const ImageRGBA8& quilt, const QuiltLayout& layout, int index);
// The quilt with a black column at the right and a row at the top where a side is odd (4:2:0 video needs even
// sides; the convention's padding is right and top, so every tile stays where a reader of the layout looks).
ImageRGBA8 evenSidedQuilt(const ImageRGBA8& quilt);

// "_qs8x6a0.75": the suffix a quilt file's stem ends with; the aspect as the shortest decimal of at most 6
// significant digits (1.77778, 0.5625).
std::string quiltSuffix(const QuiltLayout& layout);
// `stem` + quiltSuffix + `extension` (".png").
std::string quiltFileName(std::string_view stem, const QuiltLayout& layout, std::string_view extension);
// A quilt file name's columns, rows and aspect (the sizes from the image itself); nullopt when the name does
// not end in `_qs{C}x{R}a{aspect}` before its extension.
struct QuiltNameInfo {
    int columns = 0;
    int rows = 0;
    double aspect = 0.0;
};
std::optional<QuiltNameInfo> parseQuiltFileName(std::string_view fileName);

} // namespace lf::display
