#pragma once
// The lenticular interleave (thesis Eq. 4.3, DESIGN §7): a quilt becomes the image a lenticular panel shows.
//
// For panel pixel (px, py) (py counted from the top, as every image here) the normalised position is
//   x = (px + ½) / screenW,   y = (screenH − 1 − py + ½) / screenH     (y upward, like the quilt's rows)
// and the subpixel at position h ∈ {0, 1, 2} from the left shows view
//   floor(frac((x + h·s + y·t)·p − c) · N)         (clamped to N − 1 against rounding)
// with p, t, s, c from Display/Calibration.hpp. The subpixel at position h carries channel h (RGB panel) or
// 2 − h (BGR panel). The view is sampled at the pixel's place inside the view: the view keeps the quilt's
// aspect and is letterboxed onto the panel (black outside it), bilinearly between the tile's texels (clamped
// to the tile), after shifting it left by the view's zero-parallax shift (tile px; thesis: focusing is a
// transformation of x, y like Eq. 2.4). Texels are whole numbers 0..255 and the result is rounded once.
//
// The CPU reference here and interleave.comp do the same float operations in the same order on the same
// constants (interleaveConstants), so they agree exactly (tests: Tests/Display/InterleaveTests.cpp).
#include "Core/Image.hpp"
#include "Display/Calibration.hpp"
#include "Display/QuiltLayout.hpp"
#include "display_shared.h"

#include <span>

namespace lf::display {

// The pass's constants for a quilt of `layout` on the panel of `calibration`.
shader::InterleavePush interleaveConstants(const QuiltLayout& layout, const Calibration& calibration);

// The view the subpixel at position `h` (0..2, left to right) of panel pixel (px, py) shows.
int interleaveView(const shader::InterleavePush& constants, int px, int py, int h);

// The CPU reference: the panel image (screenW x screenH). `viewShifts` holds one shift per view in tile px
// (empty: none).
ImageRGBA8 interleave(const ImageRGBA8& quilt, const QuiltLayout& layout, const Calibration& calibration,
                      std::span<const float> viewShifts = {});

} // namespace lf::display
