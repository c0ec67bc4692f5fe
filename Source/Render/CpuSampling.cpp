#include "Render/CpuSampling.hpp"

namespace lf {

CpuView::CpuView(const ImageRGBA8& image) : width_(image.width), height_(image.height) {
    rgb_.resize(std::size_t(width_) * height_);
    for (std::size_t i = 0; i < rgb_.size(); ++i) {
        const std::uint8_t* p = image.rgba.data() + i * 4;
        rgb_[i] = glm::vec3(p[0], p[1], p[2]) / 255.0f;
    }
}

} // namespace lf
