#pragma once
// parameters.cfg of the HCI 4D light field benchmark: an INI file with camera intrinsics and
// extrinsics. Only the fields that define the grid's geometry are read; the rest are ignored.
#include "Core/Grid.hpp"

#include <filesystem>
#include <optional>

namespace lf {

inline constexpr const char* kHciParametersFileName = "parameters.cfg";

struct HciParameters {
    std::optional<double> focalLengthMm;  // [intrinsics] focal_length_mm
    std::optional<double> sensorSizeMm;   // [intrinsics] sensor_size_mm, along the larger image side
    std::optional<int> resolutionX;       // [intrinsics] image_resolution_x_px
    std::optional<int> resolutionY;       // [intrinsics] image_resolution_y_px
    std::optional<int> columns;           // [extrinsics] num_cams_x
    std::optional<int> rows;              // [extrinsics] num_cams_y
    std::optional<double> baselineMm;     // [extrinsics] baseline_mm
    std::optional<double> focusDistanceM; // [extrinsics] focus_distance_m
    std::optional<double> disparityMin;   // [meta] disp_min, px at image_resolution_x_px
    std::optional<double> disparityMax;   // [meta] disp_max
};

// Throws lf::Error naming the file, line and key for malformed lines and non-numeric values.
HciParameters readHciParameters(const std::filesystem::path& file);

// Fills spacing, field of view, d0 and focus range of `grid` (whose width and height must be set)
// from what `parameters` holds:
//   fovX = 2·atan(sensor / 2 / focal) when the width is the larger side (else derived from fovY),
//   spacing = baseline_mm / 1000, d0 = Δx·fx / focus_distance,
//   focusRange = [disp_min, disp_max], scaled when the views are not at image_resolution_x_px.
void applyHciParameters(const HciParameters& parameters, GridMetadata& grid);

} // namespace lf
