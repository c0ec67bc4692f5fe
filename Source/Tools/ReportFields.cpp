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
        {"method", optionName(s.method)},
        {"hypotheses", s.hypotheses},
        {"auto_range", s.autoRange},
        {"dispersion_views", s.dispersionViews},
        {"block", optionName(s.block)},
        {"block_radius", s.blockRadius},
        {"saddle_detection", s.saddleDetection},
        {"saddle_sensitivity", s.saddleSensitivity},
        {"border_detection", s.borderDetection},
        {"border_threshold", s.borderThreshold},
        {"border_tolerance", s.borderTolerance},
        {"map_divisor", s.mapDivisor},
        {"scan", optionName(s.scan)},
        {"dispersion", optionName(s.dispersion)},
        {"colour_distance", optionName(s.colourDistance)},
        {"luma_weight", s.lumaWeight},
        {"edges", optionName(s.edges)},
        {"resampling", optionName(s.resampling)},
        {"early_steps", s.earlyTerminationSteps},
        {"gradient_starts", s.gradientStarts},
        {"refine_steps", s.pyramidRefineSteps},
        {"sub_step", s.subStep},
        {"occlusion", s.occlusionDispersion},
        {"occlusion_penalty", s.occlusionPenalty},
        {"tap_sigma", s.tapSigma},
        {"guide_sigma", s.guideSigma},
        {"blend_sigma", s.blendSigma},
    };
    nlohmann::json filters = nlohmann::json::array();
    for (const MapFilter filter : s.filters) {
        filters.push_back(std::string(optionName(filter)));
    }
    json["filters"] = filters;
    if (s.depthOfField.enabled) {
        json["depth_of_field"] = {{"focus", s.depthOfField.focusDisparity},
                                  {"range", s.depthOfField.range},
                                  {"max_taps", s.depthOfField.maxKernelRadius}};
    }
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
