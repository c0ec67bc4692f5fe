#pragma once
// CPU versions of the GPU's texture sampling, used by the reference renderer. Sampling matches Vulkan
// linear filtering with clamp-to-edge (texel centres at i + 0.5); the other out-of-image modes address
// texels as Shaders/include/edge_addressing.h does (docs/method.md defines them).
#include "Core/Image.hpp"
#include "Render/FocusSettings.hpp"
#include "lf_shared.h"

#include "edge_addressing.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lf {

// The top-left texel of a bilinear sample at (x, y) in pixel units (pixel i covers [i, i + 1)) and the
// weights of its right and lower neighbours, before any out-of-image addressing.
struct TexelFootprint {
    int x0, y0;
    float ax, ay;
};

inline TexelFootprint texelFootprint(float x, float y) {
    const float fx = x - 0.5f;
    const float fy = y - 0.5f;
    const float x0f = std::floor(fx);
    const float y0f = std::floor(fy);
    return {int(x0f), int(y0f), fx - x0f, fy - y0f};
}

// The four texels and weights of a bilinear sample at (x, y), clamped to the edge: Vulkan linear filtering
// with CLAMP_TO_EDGE.
struct BilinearFootprint {
    int x0, x1, y0, y1;
    float ax, ay; // weights of x1 and y1
};

inline BilinearFootprint bilinearFootprint(float x, float y, int width, int height) {
    const TexelFootprint f = texelFootprint(x, y);
    return {std::clamp(f.x0, 0, width - 1),
            std::clamp(f.x0 + 1, 0, width - 1),
            std::clamp(f.y0, 0, height - 1),
            std::clamp(f.y0 + 1, 0, height - 1),
            f.ax,
            f.ay};
}

// The addressing of the edge modes: the shaders' own source (Shaders/include/edge_addressing.h).
using shader::alternateIndex;
using shader::catmullRomWeights;
using shader::cubicTexelIndex;
using shader::insideImage;
using shader::mirrorCoordinate;

// One view (or a level made from it) as planar float colour, converted once so the hot loop does no
// format work. The three channels are RGB or YUV as the caller made them.
class CpuView {
public:
    explicit CpuView(const ImageRGBA8& image);
    CpuView(int width, int height, std::vector<glm::vec3> texels);
    int width() const { return width_; }
    int height() const { return height_; }
    glm::vec3 texel(int x, int y) const { return texels_[std::size_t(y) * width_ + x]; }
    // Bilinear sample at (x, y) in pixel units, clamped to the edge.
    glm::vec3 sample(float x, float y) const {
        const BilinearFootprint f = bilinearFootprint(x, y, width_, height_);
        return blend(f);
    }
    // Bilinear sample with the given out-of-image sampling (blend samples like clamp; the caller drops
    // samples outside the image).
    glm::vec3 sample(float x, float y, EdgeSampling edges) const;
    // Catmull-Rom cubic sample with the given out-of-image sampling (Shaders/include/edges.glsl's
    // sampleViewCubic).
    glm::vec3 sampleCubic(float x, float y, EdgeSampling edges) const;

private:
    glm::vec3 blend(const BilinearFootprint& f) const {
        const glm::vec3 top = texel(f.x0, f.y0) * (1.0f - f.ax) + texel(f.x1, f.y0) * f.ax;
        const glm::vec3 bottom = texel(f.x0, f.y1) * (1.0f - f.ax) + texel(f.x1, f.y1) * f.ax;
        return top * (1.0f - f.ay) + bottom * f.ay;
    }
    int width_ = 0;
    int height_ = 0;
    std::vector<glm::vec3> texels_;
};

// The view converted RGB -> YUV (ColourSpace.hpp), texel by texel.
CpuView toYuv(const CpuView& view);
// The pyramid's coarse level: ceil(W/2) x ceil(H/2), texel i = source texels 2i-1 .. 2i+2 (clamped)
// weighted [1 3 3 1]/8 per axis (Shaders/view_prepare.comp).
CpuView downsampled(const CpuView& view);

// Bilinear sample of channel 0 of a float map at (x, y) in texel units, clamped at the edges; how the
// synthesis pass reads a focus map of lower resolution than the output.
inline float sampleMap(const ImageF& map, float x, float y) {
    const BilinearFootprint f = bilinearFootprint(x, y, map.width, map.height);
    const float top = map.at(f.x0, f.y0) * (1.0f - f.ax) + map.at(f.x1, f.y0) * f.ax;
    const float bottom = map.at(f.x0, f.y1) * (1.0f - f.ax) + map.at(f.x1, f.y1) * f.ax;
    return top * (1.0f - f.ay) + bottom * f.ay;
}

} // namespace lf
