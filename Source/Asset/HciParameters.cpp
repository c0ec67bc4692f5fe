#include "Asset/HciParameters.hpp"

#include "Core/Error.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

namespace lf {

namespace {

std::string trim(const std::string& text) {
    const auto begin = text.find_first_not_of(" \t\r");
    if (begin == std::string::npos) {
        return {};
    }
    const auto end = text.find_last_not_of(" \t\r");
    return text.substr(begin, end - begin + 1);
}

struct Location {
    const std::filesystem::path& file;
    int line;
    const std::string& key;
};

double parseNumber(const std::string& text, const Location& where) {
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
        fail(Errc::BadAsset, where.file.string(), " line ", where.line, ": '", where.key,
             "' must be a number, got '", text, "'");
    }
    return value;
}

double parsePositive(const std::string& text, const Location& where) {
    const double value = parseNumber(text, where);
    if (!(value > 0.0)) {
        fail(Errc::BadAsset, where.file.string(), " line ", where.line, ": '", where.key,
             "' must be greater than 0, got ", text);
    }
    return value;
}

int parseCount(const std::string& text, const Location& where) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < 1) {
        fail(Errc::BadAsset, where.file.string(), " line ", where.line, ": '", where.key,
             "' must be a positive integer, got '", text, "'");
    }
    return value;
}

} // namespace

HciParameters readHciParameters(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) {
        fail(Errc::BadAsset, "cannot read ", file.string());
    }
    HciParameters parameters;
    std::string section;
    std::string raw;
    for (int lineNumber = 1; std::getline(in, raw); ++lineNumber) {
        const std::string line = trim(raw);
        if (line.empty() || line[0] == '#' || line[0] == ';') {
            continue;
        }
        if (line.front() == '[') {
            if (line.back() != ']') {
                fail(Errc::BadAsset, file.string(), " line ", lineNumber, ": malformed section header '",
                     line, "'");
            }
            section = trim(line.substr(1, line.size() - 2));
            continue;
        }
        const auto equals = line.find('=');
        if (equals == std::string::npos) {
            fail(Errc::BadAsset, file.string(), " line ", lineNumber, ": expected 'key = value', got '", line,
                 "'");
        }
        const std::string key = trim(line.substr(0, equals));
        const std::string value = trim(line.substr(equals + 1));
        if (key.empty()) {
            fail(Errc::BadAsset, file.string(), " line ", lineNumber, ": expected 'key = value', got '", line,
                 "'");
        }
        const Location where{file, lineNumber, key};
        // Keys are matched within their section, so an unrelated key of the same name elsewhere is
        // not mistaken for geometry.
        if (section == "intrinsics" && key == "focal_length_mm") {
            parameters.focalLengthMm = parsePositive(value, where);
        } else if (section == "intrinsics" && key == "sensor_size_mm") {
            parameters.sensorSizeMm = parsePositive(value, where);
        } else if (section == "intrinsics" && key == "image_resolution_x_px") {
            parameters.resolutionX = parseCount(value, where);
        } else if (section == "intrinsics" && key == "image_resolution_y_px") {
            parameters.resolutionY = parseCount(value, where);
        } else if (section == "extrinsics" && key == "num_cams_x") {
            parameters.columns = parseCount(value, where);
        } else if (section == "extrinsics" && key == "num_cams_y") {
            parameters.rows = parseCount(value, where);
        } else if (section == "extrinsics" && key == "baseline_mm") {
            parameters.baselineMm = parsePositive(value, where);
        } else if (section == "extrinsics" && key == "focus_distance_m") {
            parameters.focusDistanceM = parsePositive(value, where);
        } else if (section == "meta" && key == "disp_min") {
            parameters.disparityMin = parseNumber(value, where);
        } else if (section == "meta" && key == "disp_max") {
            parameters.disparityMax = parseNumber(value, where);
        }
    }
    if (parameters.disparityMin && parameters.disparityMax &&
        *parameters.disparityMin > *parameters.disparityMax) {
        fail(Errc::BadAsset, file.string(), ": disp_min (", *parameters.disparityMin,
             ") is greater than disp_max (", *parameters.disparityMax, ")");
    }
    return parameters;
}

void applyHciParameters(const HciParameters& parameters, GridMetadata& grid) {
    if (parameters.focalLengthMm && parameters.sensorSizeMm) {
        // Blender's default sensor fit: the sensor size spans the larger image side.
        const double halfTan = *parameters.sensorSizeMm / 2.0 / *parameters.focalLengthMm;
        grid.fovX = grid.width >= grid.height
                        ? 2.0 * std::atan(halfTan)
                        : 2.0 * std::atan(halfTan * double(grid.width) / double(grid.height));
    }
    if (parameters.baselineMm) {
        grid.spacingX = *parameters.baselineMm / 1000.0;
        grid.spacingY = grid.spacingX;
    }
    if (parameters.focusDistanceM && parameters.baselineMm && grid.fovX > 0.0) {
        grid.d0 = grid.spacingX * grid.focalLengthX() / *parameters.focusDistanceM;
    }
    if (parameters.disparityMin && parameters.disparityMax) {
        // Disparities are in px of the rendered resolution; a downscaled copy shifts proportionally less.
        const double scale =
            parameters.resolutionX ? double(grid.width) / double(*parameters.resolutionX) : 1.0;
        grid.focusRange =
            FocusRange{float(*parameters.disparityMin * scale), float(*parameters.disparityMax * scale)};
    }
}

} // namespace lf
