#pragma once
// A minimal raster canvas for plots written as PNG: filled rectangles, lines, dots, rings and text in
// the built-in bitmap font (Core/PlotFont.hpp). Coordinates are pixels, origin top-left; anything
// outside the canvas is clipped.
#include "Core/Image.hpp"

#include <cstdint>
#include <string_view>

namespace lf {

struct PlotColour {
    std::uint8_t r = 0, g = 0, b = 0;
};

class PlotCanvas {
public:
    PlotCanvas(int width, int height, PlotColour background);

    int width() const { return image_.width; }
    int height() const { return image_.height; }
    const ImageRGBA8& image() const { return image_; }

    void pixel(int x, int y, PlotColour colour);
    void fillRect(int x0, int y0, int x1, int y1, PlotColour colour); // inclusive corners, any order
    void line(double x0, double y0, double x1, double y1, PlotColour colour, int thickness = 1);
    void dot(double x, double y, int radius, PlotColour colour);
    void ring(double x, double y, int radius, PlotColour colour);
    // Text with its top-left corner at (x, y), `scale` pixels per font pixel.
    void text(int x, int y, std::string_view text, PlotColour colour, int scale = 1);
    // Text rotated 90 degrees counter-clockwise (reads bottom to top), its bottom-left corner at (x, y).
    void textUp(int x, int y, std::string_view text, PlotColour colour, int scale = 1);

    static int textWidth(std::string_view text, int scale = 1);
    static int textHeight(int scale = 1);

private:
    ImageRGBA8 image_;
};

} // namespace lf
