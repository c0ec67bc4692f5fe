#pragma once
// Dispersion of the views' colours at one tap (DESIGN §2; docs/method.md defines each metric), one sample at
// a time: Shaders/include/dispersion.h, the GPU's own source, for C++ callers.
#include "Render/FocusSettings.hpp"
#include "Render/ScanKernel.hpp"

#include <glm/glm.hpp>

namespace lf {

class Dispersion {
public:
    Dispersion(DispersionMetric metric, const glm::vec3& weights)
        : metric_(int(metric)), weights_(weights), state_(kernel_.dispersionBegin(0)) {}

    void add(const glm::vec3& x) { kernel_.dispersionAdd(state_, x, metric_, weights_); }
    float value() { return kernel_.dispersionValue(state_, metric_, weights_); }
    int count() const { return state_.count; }

private:
    shader::DispersionKernel kernel_;
    int metric_;
    glm::vec3 weights_;
    shader::DispersionKernel::Dispersion state_;
};

} // namespace lf
