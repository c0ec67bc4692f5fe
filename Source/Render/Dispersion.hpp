#pragma once
// Dispersion of the views' colours at one tap (DESIGN §2), one sample at a time; docs/method.md defines
// each metric. Same operations in the same order as Shaders/include/dispersion.glsl; keep them in step.
#include "Render/ColourSpace.hpp"
#include "Render/FocusSettings.hpp"

#include <glm/glm.hpp>

#include <array>
#include <limits>

namespace lf {

class Dispersion {
public:
    Dispersion(DispersionMetric metric, const glm::vec3& weights) : metric_(metric), weights_(weights) {}

    void add(const glm::vec3& x) {
        ++count_;
        switch (metric_) {
        case DispersionMetric::Variance: { // Welford on the colour distance (thesis Alg. 6, a true variance)
            const glm::vec3 before = mean_;
            mean_ += (x - mean_) / float(count_);
            m2_ += colourDistance(x - before, weights_) * colourDistance(x - mean_, weights_);
            break;
        }
        case DispersionMetric::TotalRange: { // spread of the distances from the origin
            const float norm = colourDistance(x, weights_);
            low_.x = std::min(low_.x, norm);
            high_.x = std::max(high_.x, norm);
            break;
        }
        case DispersionMetric::ElementRange:
            low_ = glm::min(low_, x);
            high_ = glm::max(high_, x);
            break;
        case DispersionMetric::MeanAbsoluteDifference:
            for (int j = 0; j + 1 < count_; ++j) {
                sum_ += colourDistance(x - samples_[std::size_t(j)], weights_);
            }
            samples_[std::size_t(count_ - 1)] = x;
            break;
        }
    }

    float value() const {
        if (count_ < 2) {
            return 0.0f;
        }
        switch (metric_) {
        case DispersionMetric::Variance:
            return m2_ / float(count_ - 1);
        case DispersionMetric::TotalRange:
            return high_.x - low_.x;
        case DispersionMetric::ElementRange:
            return colourDistance(high_ - low_, weights_);
        case DispersionMetric::MeanAbsoluteDifference:
            break;
        }
        return sum_ / float(count_ * (count_ - 1) / 2);
    }

    int count() const { return count_; }

private:
    static constexpr float kHuge = 3.4e38f;
    DispersionMetric metric_;
    glm::vec3 weights_;
    int count_ = 0;
    glm::vec3 mean_{0.0f};
    float m2_ = 0.0f;
    glm::vec3 low_{kHuge};
    glm::vec3 high_{-kHuge};
    float sum_ = 0.0f;
    std::array<glm::vec3, 16> samples_{}; // at most 16 dispersion views
};

} // namespace lf
