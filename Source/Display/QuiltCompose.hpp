#pragma once
// Views into quilt tiles. A tile shows a frame of the quilt's aspect (QuiltLayout::aspect, which the display
// stretches the tile to); a view of another aspect is letterboxed into it (black bars, nothing lost) or
// cropped to fill it. Each view is shifted by its zero-parallax shift first, repeating its edge pixels where
// the shift uncovers the border (thesis §4.1.2), and sampled bilinearly.
#include "Core/Image.hpp"
#include "Display/QuiltLayout.hpp"

#include <span>

namespace lf::display {

enum class TileFit {
    Letterbox, // the whole view, bars where the aspects differ
    Crop,      // the view's centre fills the tile
};

// One view (`shift` native px to the right) resampled into a tile of the layout.
ImageRGBA8 viewToTile(const ImageRGBA8& view, float shift, const QuiltLayout& layout, TileFit fit);

// The quilt of `views` (layout.viewCount() of them, leftmost first) with shifts[i] native px each.
ImageRGBA8 composeQuilt(std::span<const ImageRGBA8> views, std::span<const float> shifts,
                        const QuiltLayout& layout, TileFit fit);

// Tile px per native px of a `viewWidth` x `viewHeight` view placed in the layout's tiles (horizontal): what
// turns a shift or a ghost width in native px into tile px.
float tilePixelsPerViewPixel(const QuiltLayout& layout, int viewWidth, int viewHeight, TileFit fit);

} // namespace lf::display
