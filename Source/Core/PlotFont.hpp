#pragma once
// A built-in 5 x 7 bitmap font (ASCII 32..126) for plot labels, so plots need no font files.
#include <array>
#include <cstdint>

namespace lf {

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 8; // 7 rows plus one for descenders
constexpr int kGlyphAdvance = 6;

// Columns of the glyph left to right; bit r of a column is row r from the top. Unknown characters get
// the glyph of '?'.
std::array<std::uint8_t, kGlyphWidth> glyph(char c);

} // namespace lf
