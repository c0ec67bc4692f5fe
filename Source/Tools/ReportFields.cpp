#include "Tools/ReportFields.hpp"

#include "Render/FocusOptionNames.hpp"
#include "Tools/CommonOptions.hpp"

#include <cmath>
#include <cstdio>

namespace lf::tools {

nlohmann::json finiteOrNull(double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json();
}

nlohmann::json settingsJson(const FocusSettings& s) {
    nlohmann::json json = {
        {"method", methodName(s.method)},
        {"hypotheses", s.hypotheses},
        {"auto_range", s.autoRange},
        {"dispersion_views", s.dispersionViews},
        {"block", blockName(s.block)},
        {"block_radius", s.blockRadius},
        {"saddle_detection", s.saddleDetection},
        {"saddle_sensitivity", s.saddleSensitivity},
        {"border_detection", s.borderDetection},
        {"median_passes", s.medianPasses},
        {"map_divisor", s.mapDivisor},
        {"scan", optionName(s.scan)},
        {"dispersion", optionName(s.dispersion)},
        {"colour_distance", optionName(s.colourDistance)},
        {"luma_weight", s.lumaWeight},
        {"edges", optionName(s.edges)},
        {"early_steps", s.earlyTerminationSteps},
        {"gradient_starts", s.gradientStarts},
        {"refine_steps", s.pyramidRefineSteps},
    };
    if (s.method == FocusMethod::Blend) {
        json["fixed_focus"] = s.fixedFocus;
    }
    return json;
}

std::string decibels(double value) {
    if (!std::isfinite(value)) {
        return "inf";
    }
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.2f", value);
    return buffer;
}

} // namespace lf::tools
