#pragma once
// Small calibrations, quilts and scenes shared by the display tests.
#include "Asset/SyntheticScene.hpp"
#include "Display/Calibration.hpp"
#include "Display/QuiltLayout.hpp"
#include "TestGrids.hpp"

#include <cstdint>

namespace lf::test {

// A panel of `width` x `height` px whose lenses repeat about every 5.6 px with a slant of 1 / 7, like a
// Looking Glass Portrait's (Content/Display/sample_calibration.json) scaled down to a test's size.
inline display::Calibration smallCalibration(int width, int height, bool flipX = false, bool bgr = false) {
    display::Calibration calibration;
    calibration.screenWidth = width;
    calibration.screenHeight = height;
    calibration.dpi = 324.0;
    calibration.slope = -7.1;
    calibration.pitch = 324.0 / 5.6 / 0.99; // lens periods per inch: ~5.6 px per period after the slant
    calibration.center = 0.37;
    calibration.flipX = flipX;
    calibration.bgr = bgr;
    return calibration;
}

// A quilt of random bytes (alpha 255): every texel differs, so a wrong tile, texel or weight shows.
inline ImageRGBA8 noiseQuilt(const display::QuiltLayout& layout, std::uint32_t seed) {
    ImageRGBA8 quilt(layout.width, layout.height);
    std::uint32_t state = seed * 2654435761u + 1u;
    for (std::size_t i = 0; i < quilt.rgba.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        quilt.rgba[i] = (i % 4 == 3) ? 255 : std::uint8_t(state >> 24);
    }
    return quilt;
}

// A dominant textured plane at `plane` covering the middle ~70 % of a width x height view, over a
// background at `background`, with a small square at `extra` (a third depth, so the map is not two-valued).
inline SyntheticScene dominantPlaneScene(int width, int height, float plane, float background, float extra) {
    SyntheticScene scene;
    SyntheticLayer back;
    back.disparity = background;
    back.texture = randomTexture(11, 5, 4.0, 16.0);
    SyntheticLayer front;
    front.disparity = plane;
    front.rect = LayerRect{0.08 * width, 0.08 * height, 0.92 * width, 0.92 * height};
    front.texture = randomTexture(23, 5, 4.0, 16.0);
    SyntheticLayer square;
    square.disparity = extra;
    square.rect = LayerRect{0.1 * width, 0.1 * height, 0.3 * width, 0.3 * height};
    square.texture = randomTexture(37, 4, 4.0, 12.0);
    scene.layers = {back, front, square};
    return scene;
}

} // namespace lf::test
