#pragma once
// Fields shared by the reports of `lightfield eval` and `lightfield compare`, so both spell the focus
// settings and non-finite numbers the same. For the tool's .cpp files (nlohmann_json is private to it).
#include "Render/FocusSettings.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace lf::tools {

// JSON has no infinity; null says "not a finite number" without inventing a value.
nlohmann::json finiteOrNull(double value);
// The "settings" object: method, hypotheses, auto_range, dispersion_views, block, block_radius,
// saddle_detection, saddle_sensitivity, border_detection, map_divisor, filters (+ fixed_focus,
// depth_of_field).
nlohmann::json settingsJson(const FocusSettings& settings);
// "%.2f", or "inf" for an infinite PSNR.
std::string decibels(double value);

} // namespace lf::tools
