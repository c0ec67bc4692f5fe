#include "Core/PlotCanvas.hpp"

#include "Core/PlotFont.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

PlotCanvas::PlotCanvas(int width, int height, PlotColour background) : image_(width, height) {
    fillRect(0, 0, width - 1, height - 1, background);
}

void PlotCanvas::pixel(int x, int y, PlotColour colour) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) {
        return;
    }
    std::uint8_t* p = image_.pixel(x, y);
    p[0] = colour.r;
    p[1] = colour.g;
    p[2] = colour.b;
    p[3] = 255;
}

void PlotCanvas::fillRect(int x0, int y0, int x1, int y1, PlotColour colour) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y) {
        for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) {
            pixel(x, y, colour);
        }
    }
}

void PlotCanvas::line(double x0, double y0, double x1, double y1, PlotColour colour, int thickness) {
    // Steps of at most one pixel along the longer axis; a square brush gives the thickness.
    const double steps = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1.0});
    const int half = thickness / 2;
    for (int i = 0; i <= int(steps); ++i) {
        const double t = double(i) / steps;
        const int x = int(std::lround(x0 + (x1 - x0) * t));
        const int y = int(std::lround(y0 + (y1 - y0) * t));
        fillRect(x - half, y - half, x - half + thickness - 1, y - half + thickness - 1, colour);
    }
}

void PlotCanvas::dot(double x, double y, int radius, PlotColour colour) {
    const int cx = int(std::lround(x));
    const int cy = int(std::lround(y));
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            if (dx * dx + dy * dy <= radius * radius) {
                pixel(cx + dx, cy + dy, colour);
            }
        }
    }
}

void PlotCanvas::ring(double x, double y, int radius, PlotColour colour) {
    const int cx = int(std::lround(x));
    const int cy = int(std::lround(y));
    const int inner = (radius - 1) * (radius - 1);
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            const int r2 = dx * dx + dy * dy;
            if (r2 <= radius * radius && r2 > inner) {
                pixel(cx + dx, cy + dy, colour);
            }
        }
    }
}

void PlotCanvas::text(int x, int y, std::string_view text, PlotColour colour, int scale) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto columns = glyph(text[i]);
        const int left = x + int(i) * kGlyphAdvance * scale;
        for (int column = 0; column < kGlyphWidth; ++column) {
            for (int row = 0; row < kGlyphHeight; ++row) {
                if ((columns[std::size_t(column)] >> row) & 1u) {
                    fillRect(left + column * scale, y + row * scale, left + (column + 1) * scale - 1,
                             y + (row + 1) * scale - 1, colour);
                }
            }
        }
    }
}

void PlotCanvas::textUp(int x, int y, std::string_view text, PlotColour colour, int scale) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto columns = glyph(text[i]);
        const int bottom = y - int(i) * kGlyphAdvance * scale;
        for (int column = 0; column < kGlyphWidth; ++column) {
            for (int row = 0; row < kGlyphHeight; ++row) {
                if ((columns[std::size_t(column)] >> row) & 1u) {
                    // Font (column, row) -> canvas (x + row, bottom - column).
                    fillRect(x + row * scale, bottom - (column + 1) * scale + 1, x + (row + 1) * scale - 1,
                             bottom - column * scale, colour);
                }
            }
        }
    }
}

int PlotCanvas::textWidth(std::string_view text, int scale) {
    return text.empty() ? 0 : (int(text.size()) * kGlyphAdvance - 1) * scale;
}

int PlotCanvas::textHeight(int scale) {
    return kGlyphHeight * scale;
}

} // namespace lf
