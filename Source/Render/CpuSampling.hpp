#pragma once
// CPU versions of the GPU's texture sampling and dispersion, used by the reference renderer.
// Sampling matches Vulkan linear filtering with clamp-to-edge: texel centres at i + 0.5.
#include "Core/Image.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace lf {

// The four texels and weights of a bilinear sample at (x, y) in pixel units (pixel i covers [i, i + 1)),
// clamped to the edge: Vulkan linear filtering with CLAMP_TO_EDGE.
struct BilinearFootprint {
    int x0, x1, y0, y1;
    float ax, ay; // weights of x1 and y1
};

inline BilinearFootprint bilinearFootprint(float x, float y, int width, int height) {
    const float fx = x - 0.5f;
    const float fy = y - 0.5f;
    const float x0f = std::floor(fx);
    const float y0f = std::floor(fy);
    const int x0 = int(x0f);
    const int y0 = int(y0f);
    return {std::clamp(x0, 0, width - 1),
            std::clamp(x0 + 1, 0, width - 1),
            std::clamp(y0, 0, height - 1),
            std::clamp(y0 + 1, 0, height - 1),
            fx - x0f,
            fy - y0f};
}

// One view as planar float RGB, converted once so the hot loop does no format work.
class CpuView {
public:
    explicit CpuView(const ImageRGBA8& image);
    int width() const { return width_; }
    int height() const { return height_; }
    // Bilinear sample at (x, y) in pixel units.
    glm::vec3 sample(float x, float y) const {
        const BilinearFootprint f = bilinearFootprint(x, y, width_, height_);
        const glm::vec3 top = texel(f.x0, f.y0) * (1.0f - f.ax) + texel(f.x1, f.y0) * f.ax;
        const glm::vec3 bottom = texel(f.x0, f.y1) * (1.0f - f.ax) + texel(f.x1, f.y1) * f.ax;
        return top * (1.0f - f.ay) + bottom * f.ay;
    }

private:
    glm::vec3 texel(int x, int y) const { return rgb_[std::size_t(y) * width_ + x]; }
    int width_ = 0;
    int height_ = 0;
    std::vector<glm::vec3> rgb_;
};

// Bilinear sample of channel 0 of a float map at (x, y) in texel units, clamped at the edges; how the
// synthesis pass reads a focus map of lower resolution than the output.
inline float sampleMap(const ImageF& map, float x, float y) {
    const BilinearFootprint f = bilinearFootprint(x, y, map.width, map.height);
    const float top = map.at(f.x0, f.y0) * (1.0f - f.ax) + map.at(f.x1, f.y0) * f.ax;
    const float bottom = map.at(f.x0, f.y1) * (1.0f - f.ax) + map.at(f.x1, f.y1) * f.ax;
    return top * (1.0f - f.ay) + bottom * f.ay;
}

inline float chebyshev(const glm::vec3& a, const glm::vec3& b) {
    const glm::vec3 d = glm::abs(a - b);
    return std::max(d.x, std::max(d.y, d.z));
}

// Welford's one-pass variance with the Chebyshev colour distance (thesis Alg. 6, as a true variance):
// m2 accumulates dist(x, mean_before) · dist(x, mean_after); variance = m2 / (n − 1).
struct WelfordChebyshev {
    int count = 0;
    glm::vec3 mean{0.0f};
    float m2 = 0.0f;

    void add(const glm::vec3& x) {
        ++count;
        const glm::vec3 before = mean;
        mean += (x - mean) / float(count);
        m2 += chebyshev(x, before) * chebyshev(x, mean);
    }
    float variance() const { return count > 1 ? m2 / float(count - 1) : 0.0f; }
};

} // namespace lf
