#include "Core/Image.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

ImageF toFloat(const ImageRGBA8& image) {
    ImageF result(image.width, image.height, 4);
    for (std::size_t i = 0; i < image.rgba.size(); ++i) {
        result.data[i] = float(image.rgba[i]) / 255.0f;
    }
    return result;
}

ImageRGBA8 toRGBA8(const ImageF& image) {
    ImageRGBA8 result(image.width, image.height);
    auto quantise = [](float v) {
        return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const float* in = image.pixel(x, y);
            std::uint8_t* out = result.pixel(x, y);
            if (image.channels >= 3) {
                out[0] = quantise(in[0]);
                out[1] = quantise(in[1]);
                out[2] = quantise(in[2]);
                out[3] = image.channels == 4 ? quantise(in[3]) : 255;
            } else {
                out[0] = out[1] = out[2] = quantise(in[0]);
                out[3] = 255;
            }
        }
    }
    return result;
}

} // namespace lf
