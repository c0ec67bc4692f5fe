#include "Render/CpuSampling.hpp"

#include "Render/ColourSpace.hpp"

#include <array>

namespace lf {

CpuView::CpuView(const ImageRGBA8& image) : width_(image.width), height_(image.height) {
    texels_.resize(std::size_t(width_) * height_);
    for (std::size_t i = 0; i < texels_.size(); ++i) {
        const std::uint8_t* p = image.rgba.data() + i * 4;
        texels_[i] = glm::vec3(p[0], p[1], p[2]) / 255.0f;
    }
}

CpuView::CpuView(int width, int height, std::vector<glm::vec3> texels)
    : width_(width), height_(height), texels_(std::move(texels)) {}

glm::vec3 CpuView::sample(float x, float y, EdgeSampling edges) const {
    if (edges == EdgeSampling::Mirror) {
        return sample(mirrorCoordinate(x, float(width_)), mirrorCoordinate(y, float(height_)));
    }
    if (edges == EdgeSampling::Alternate) {
        const TexelFootprint f = texelFootprint(x, y);
        if (f.x0 < 0 || f.y0 < 0 || f.x0 + 1 > width_ - 1 || f.y0 + 1 > height_ - 1) {
            return blend({alternateIndex(f.x0, width_), alternateIndex(f.x0 + 1, width_),
                          alternateIndex(f.y0, height_), alternateIndex(f.y0 + 1, height_), f.ax, f.ay});
        }
    }
    return sample(x, y);
}

glm::vec3 CpuView::sampleCubic(float x, float y, EdgeSampling edges) const {
    if (edges == EdgeSampling::Mirror) {
        x = mirrorCoordinate(x, float(width_));
        y = mirrorCoordinate(y, float(height_));
    }
    const TexelFootprint f = texelFootprint(x, y);
    const glm::vec4 wx = catmullRomWeights(f.ax);
    const glm::vec4 wy = catmullRomWeights(f.ay);
    glm::vec3 sum(0.0f);
    for (int j = 0; j < 4; ++j) {
        const int row = cubicTexelIndex(f.y0 - 1 + j, height_, int(edges));
        glm::vec3 line(0.0f);
        for (int i = 0; i < 4; ++i) {
            line += wx[i] * texel(cubicTexelIndex(f.x0 - 1 + i, width_, int(edges)), row);
        }
        sum += wy[j] * line;
    }
    return sum;
}

CpuView toYuv(const CpuView& view) {
    std::vector<glm::vec3> texels(std::size_t(view.width()) * view.height());
    for (int y = 0; y < view.height(); ++y) {
        for (int x = 0; x < view.width(); ++x) {
            texels[std::size_t(y) * view.width() + x] = rgbToYuv(view.texel(x, y));
        }
    }
    return CpuView(view.width(), view.height(), std::move(texels));
}

CpuView downsampled(const CpuView& view) {
    constexpr std::array<float, 4> kTent{0.125f, 0.375f, 0.375f, 0.125f};
    const int width = (view.width() + 1) / 2;
    const int height = (view.height() + 1) / 2;
    std::vector<glm::vec3> texels(std::size_t(width) * height);
    for (int ty = 0; ty < height; ++ty) {
        for (int tx = 0; tx < width; ++tx) {
            glm::vec3 colour(0.0f);
            for (int j = 0; j < 4; ++j) {
                const int y = std::clamp(2 * ty - 1 + j, 0, view.height() - 1);
                glm::vec3 row(0.0f);
                for (int i = 0; i < 4; ++i) {
                    const int x = std::clamp(2 * tx - 1 + i, 0, view.width() - 1);
                    row += kTent[std::size_t(i)] * view.texel(x, y);
                }
                colour += kTent[std::size_t(j)] * row;
            }
            texels[std::size_t(ty) * width + tx] = colour;
        }
    }
    return CpuView(width, height, std::move(texels));
}

} // namespace lf
