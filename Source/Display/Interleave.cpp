// Built with -ffp-contract=off (Source/Display/CMakeLists.txt): no fused multiply-add, like the shader's
// `precise`, so both round every step alike.
#include "Display/Interleave.hpp"

#include "Core/Error.hpp"
#include "Render/ParallelFor.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace lf::display {
namespace {

struct Sampler {
    const ImageRGBA8& quilt;
    const shader::InterleavePush& pc;
    std::span<const float> shifts;

    float texel(int originX, int originY, int x, int y, int channel) const {
        return float(quilt.pixel(originX + x, originY + y)[channel]);
    }

    // interleave.comp's sampleView, step for step.
    float sample(int view, float u, float v, int channel) const {
        if (u < 0.0f || u >= 1.0f || v < 0.0f || v >= 1.0f)
            return 0.0f;
        const int originX = (view % pc.columns) * pc.tileSize.x;
        const int originY = pc.quiltSize.y - (view / pc.columns + 1) * pc.tileSize.y;
        const float shift = shifts.empty() ? 0.0f : shifts[std::size_t(view)];
        const float tx = u * float(pc.tileSize.x) - 0.5f - shift;
        const float ty = (1.0f - v) * float(pc.tileSize.y) - 0.5f;
        const float x0 = std::floor(tx);
        const float y0 = std::floor(ty);
        const float fx = tx - x0;
        const float fy = ty - y0;
        const int ix0 = std::clamp(int(x0), 0, pc.tileSize.x - 1);
        const int ix1 = std::clamp(int(x0) + 1, 0, pc.tileSize.x - 1);
        const int iy0 = std::clamp(int(y0), 0, pc.tileSize.y - 1);
        const int iy1 = std::clamp(int(y0) + 1, 0, pc.tileSize.y - 1);
        const float top = texel(originX, originY, ix0, iy0, channel) * (1.0f - fx) +
                          texel(originX, originY, ix1, iy0, channel) * fx;
        const float bottom = texel(originX, originY, ix0, iy1, channel) * (1.0f - fx) +
                             texel(originX, originY, ix1, iy1, channel) * fx;
        const float value = top * (1.0f - fy) + bottom * fy;
        return std::clamp(std::floor(value + 0.5f), 0.0f, 255.0f);
    }
};

float panelX(const shader::InterleavePush& pc, int px) {
    return (float(px) + 0.5f) * pc.invScreen.x;
}
float panelY(const shader::InterleavePush& pc, int py) {
    return (float(pc.screenSize.y - 1 - py) + 0.5f) * pc.invScreen.y;
}
int viewAt(const shader::InterleavePush& pc, float x, float y, int h) {
    const float phase = ((x + float(h) * pc.subpixel) + y * pc.tilt) * pc.pitch - pc.centre;
    const float fraction = phase - std::floor(phase);
    return std::clamp(int(std::floor(fraction * float(pc.views))), 0, pc.views - 1);
}

} // namespace

shader::InterleavePush interleaveConstants(const QuiltLayout& layout, const Calibration& calibration) {
    validate(layout);
    const LenticularConstants lens = lenticularConstants(calibration);
    shader::InterleavePush pc{};
    pc.screenSize = {calibration.screenWidth, calibration.screenHeight};
    pc.tileSize = {layout.tileWidth(), layout.tileHeight()};
    pc.quiltSize = {layout.width, layout.height};
    pc.columns = layout.columns;
    pc.views = layout.viewCount();
    pc.invScreen = {float(1.0 / calibration.screenWidth), float(1.0 / calibration.screenHeight)};
    pc.pitch = float(lens.pitch);
    pc.tilt = float(lens.tilt);
    pc.subpixel = float(lens.subpixel);
    pc.centre = float(lens.centre);
    // Letterbox: the view keeps the quilt's aspect and fills the panel's width or height.
    const double screenAspect = double(calibration.screenWidth) / double(calibration.screenHeight);
    double scaleX = 1.0;
    double scaleY = 1.0;
    if (layout.aspect >= screenAspect)
        scaleY = layout.aspect / screenAspect; // a wider view: bars above and below
    else
        scaleX = screenAspect / layout.aspect; // a taller view: bars left and right
    pc.frameScale = {float(scaleX), float(scaleY)};
    pc.frameOffset = {float(0.5 - 0.5 * scaleX), float(0.5 - 0.5 * scaleY)};
    pc.bgr = calibration.bgr ? 1u : 0u;
    return pc;
}

int interleaveView(const shader::InterleavePush& constants, int px, int py, int h) {
    return viewAt(constants, panelX(constants, px), panelY(constants, py), h);
}

ImageRGBA8 interleave(const ImageRGBA8& quilt, const QuiltLayout& layout, const Calibration& calibration,
                      std::span<const float> viewShifts) {
    const shader::InterleavePush pc = interleaveConstants(layout, calibration);
    if (quilt.width != layout.width || quilt.height != layout.height)
        fail(Errc::InvalidArgument, "quilt image is ", quilt.width, "x", quilt.height,
             " px, its layout says ", layout.width, "x", layout.height);
    if (!viewShifts.empty() && int(viewShifts.size()) != pc.views)
        fail(Errc::InvalidArgument, "interleave: ", viewShifts.size(), " view shifts for ", pc.views,
             " views");
    const Sampler sampler{quilt, pc, viewShifts};
    ImageRGBA8 panel(pc.screenSize.x, pc.screenSize.y);
    parallelFor(pc.screenSize.y, [&](int py) {
        for (int px = 0; px < pc.screenSize.x; ++px) {
            const float x = panelX(pc, px);
            const float y = panelY(pc, py);
            const float u = x * pc.frameScale.x + pc.frameOffset.x;
            const float v = y * pc.frameScale.y + pc.frameOffset.y;
            std::uint8_t* out = panel.pixel(px, py);
            for (int h = 0; h < 3; ++h) {
                const int channel = pc.bgr ? 2 - h : h;
                out[channel] = std::uint8_t(sampler.sample(viewAt(pc, x, y, h), u, v, channel));
            }
            out[3] = 255;
        }
    });
    return panel;
}

} // namespace lf::display
