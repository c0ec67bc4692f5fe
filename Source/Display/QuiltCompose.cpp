#include "Display/QuiltCompose.hpp"

#include "Core/Error.hpp"
#include "Render/ParallelFor.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lf::display {
namespace {

// The part of the view a tile shows, in view coordinates [0, 1]: u = tileU·scale.x + offset.x.
struct FrameMapping {
    double scaleX = 1.0, scaleY = 1.0, offsetX = 0.0, offsetY = 0.0;
};

FrameMapping frameMapping(const QuiltLayout& layout, int viewWidth, int viewHeight, TileFit fit) {
    const double viewAspect = double(viewWidth) / double(viewHeight);
    FrameMapping m;
    // Letterbox shows more than the view across the shorter fit (scale > 1), crop less (scale < 1).
    const bool wider = viewAspect > layout.aspect;
    const double ratio = wider ? viewAspect / layout.aspect : layout.aspect / viewAspect;
    const double scale = fit == TileFit::Letterbox ? ratio : 1.0 / ratio;
    if (wider == (fit == TileFit::Letterbox))
        m.scaleY = scale; // letterbox a wide view: bars above and below; crop a tall view: its middle band
    else
        m.scaleX = scale;
    m.offsetX = 0.5 - 0.5 * m.scaleX;
    m.offsetY = 0.5 - 0.5 * m.scaleY;
    return m;
}

} // namespace

float tilePixelsPerViewPixel(const QuiltLayout& layout, int viewWidth, int viewHeight, TileFit fit) {
    const FrameMapping m = frameMapping(layout, viewWidth, viewHeight, fit);
    // The tile's width covers scaleX view widths.
    return float(double(layout.tileWidth()) / (m.scaleX * double(viewWidth)));
}

ImageRGBA8 viewToTile(const ImageRGBA8& view, float shift, const QuiltLayout& layout, TileFit fit) {
    validate(layout);
    if (view.empty())
        fail(Errc::InvalidArgument, "an empty view cannot fill a quilt tile");
    const int tileWidth = layout.tileWidth();
    const int tileHeight = layout.tileHeight();
    const FrameMapping m = frameMapping(layout, view.width, view.height, fit);
    ImageRGBA8 tile(tileWidth, tileHeight);
    for (int y = 0; y < tileHeight; ++y)
        for (int x = 0; x < tileWidth; ++x) {
            const double u = (x + 0.5) / tileWidth * m.scaleX + m.offsetX;
            const double v = (y + 0.5) / tileHeight * m.scaleY + m.offsetY;
            std::uint8_t* out = tile.pixel(x, y);
            if (u < 0.0 || u >= 1.0 || v < 0.0 || v >= 1.0) {
                out[0] = out[1] = out[2] = 0;
                out[3] = 255;
                continue;
            }
            const double sx = u * view.width - 0.5 - shift;
            const double sy = v * view.height - 0.5;
            const double x0 = std::floor(sx);
            const double y0 = std::floor(sy);
            const double fx = sx - x0;
            const double fy = sy - y0;
            const int ix0 = std::clamp(int(x0), 0, view.width - 1);
            const int ix1 = std::clamp(int(x0) + 1, 0, view.width - 1);
            const int iy0 = std::clamp(int(y0), 0, view.height - 1);
            const int iy1 = std::clamp(int(y0) + 1, 0, view.height - 1);
            for (int c = 0; c < 4; ++c) {
                const double top = view.pixel(ix0, iy0)[c] * (1.0 - fx) + view.pixel(ix1, iy0)[c] * fx;
                const double bottom = view.pixel(ix0, iy1)[c] * (1.0 - fx) + view.pixel(ix1, iy1)[c] * fx;
                out[c] = std::uint8_t(std::clamp(std::lround(top * (1.0 - fy) + bottom * fy), 0L, 255L));
            }
        }
    return tile;
}

ImageRGBA8 composeQuilt(std::span<const ImageRGBA8> views, std::span<const float> shifts,
                        const QuiltLayout& layout, TileFit fit) {
    validate(layout);
    if (int(views.size()) != layout.viewCount() || shifts.size() != views.size())
        fail(Errc::InvalidArgument, "a quilt of ", layout.columns, "x", layout.rows, " needs ",
             layout.viewCount(), " views and shifts, got ", views.size(), " and ", shifts.size());
    std::vector<ImageRGBA8> tiles(views.size());
    parallelFor(int(views.size()), [&](int i) {
        tiles[std::size_t(i)] = viewToTile(views[std::size_t(i)], shifts[std::size_t(i)], layout, fit);
    });
    return assembleQuilt(layout, tiles);
}

} // namespace lf::display
