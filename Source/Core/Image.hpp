#pragma once
// Plain CPU images. Views are 8-bit RGBA (what the GPU samples); maps and rendered results are float.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lf {

// 8-bit RGBA, rows top to bottom, alpha always 255 for loaded views.
struct ImageRGBA8 {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4

    ImageRGBA8() = default;
    ImageRGBA8(int w, int h) : width(w), height(h), rgba(std::size_t(w) * std::size_t(h) * 4, 255) {}
    std::uint8_t* pixel(int x, int y) { return rgba.data() + (std::size_t(y) * width + x) * 4; }
    const std::uint8_t* pixel(int x, int y) const { return rgba.data() + (std::size_t(y) * width + x) * 4; }
    bool empty() const { return width == 0 || height == 0; }
};

// Float image with 1 to 4 interleaved channels, rows top to bottom. Colours are in [0, 1].
struct ImageF {
    int width = 0;
    int height = 0;
    int channels = 0;
    std::vector<float> data; // width * height * channels

    ImageF() = default;
    ImageF(int w, int h, int c, float fill = 0.0f)
        : width(w), height(h), channels(c), data(std::size_t(w) * std::size_t(h) * c, fill) {}
    float* pixel(int x, int y) { return data.data() + (std::size_t(y) * width + x) * channels; }
    const float* pixel(int x, int y) const { return data.data() + (std::size_t(y) * width + x) * channels; }
    float& at(int x, int y, int channel = 0) { return pixel(x, y)[channel]; }
    float at(int x, int y, int channel = 0) const { return pixel(x, y)[channel]; }
    bool empty() const { return width == 0 || height == 0; }
};

// Converts an 8-bit view to float RGBA in [0, 1].
ImageF toFloat(const ImageRGBA8& image);
// Quantises a float image (1, 3 or 4 channels, clamped to [0, 1]) to 8-bit RGBA.
ImageRGBA8 toRGBA8(const ImageF& image);

} // namespace lf
