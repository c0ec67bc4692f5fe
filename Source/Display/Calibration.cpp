#include "Display/Calibration.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace lf::display {
namespace {

using nlohmann::json;

// A field's number: a JSON number, or {"value": number} as a device writes it. nullopt when absent.
std::optional<double> number(const json& root, const char* field, const std::string& source) {
    const auto it = root.find(field);
    if (it == root.end())
        return std::nullopt;
    const json* value = &*it;
    if (value->is_object()) {
        const auto inner = value->find("value");
        if (inner == value->end())
            fail(Errc::BadAsset, "calibration ", source, ": field '", field,
                 "' is an object without a \"value\"");
        value = &*inner;
    }
    if (!value->is_number())
        fail(Errc::BadAsset, "calibration ", source, ": field '", field, "' is not a number (", value->dump(),
             ")");
    const double result = value->get<double>();
    if (!std::isfinite(result))
        fail(Errc::BadAsset, "calibration ", source, ": field '", field, "' is not finite");
    return result;
}

double required(const json& root, const char* field, const std::string& source) {
    const auto value = number(root, field, source);
    if (!value)
        fail(Errc::BadAsset, "calibration ", source, ": field '", field, "' is missing");
    return *value;
}

int wholeSide(const json& root, const char* field, const std::string& source) {
    const double value = required(root, field, source);
    if (value != std::floor(value) || value < 1.0 || value > double(kMaxImageSide))
        fail(Errc::BadAsset, "calibration ", source, ": field '", field,
             "' must be a whole number of px in 1..", kMaxImageSide, ", got ", value);
    return int(value);
}

bool zeroOrOne(const json& root, const char* field, const std::string& source) {
    const auto value = number(root, field, source);
    if (!value)
        return false;
    if (*value != 0.0 && *value != 1.0)
        fail(Errc::BadAsset, "calibration ", source, ": field '", field, "' must be 0 or 1, got ", *value);
    return *value == 1.0;
}

} // namespace

Calibration parseCalibration(std::string_view text, const std::string& source) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& error) {
        fail(Errc::BadAsset, "calibration ", source, " is not valid JSON: ", error.what());
    }
    if (!root.is_object())
        fail(Errc::BadAsset, "calibration ", source, ": expected a JSON object");
    Calibration calibration;
    calibration.pitch = required(root, "pitch", source);
    calibration.slope = required(root, "slope", source);
    calibration.center = required(root, "center", source);
    calibration.dpi = required(root, "DPI", source);
    calibration.screenWidth = wholeSide(root, "screenW", source);
    calibration.screenHeight = wholeSide(root, "screenH", source);
    calibration.flipX = zeroOrOne(root, "flipImageX", source);
    calibration.bgr = zeroOrOne(root, "flipSubp", source);
    if (const auto order = root.find("subpixelOrder"); order != root.end()) {
        if (!order->is_string() || (*order != "RGB" && *order != "BGR"))
            fail(Errc::BadAsset, "calibration ", source,
                 ": field 'subpixelOrder' must be \"RGB\" or \"BGR\", got ", order->dump());
        calibration.bgr = *order == "BGR";
    }
    if (const auto cone = number(root, "viewCone", source))
        calibration.viewConeDegrees = *cone;

    if (!(calibration.pitch > 0.0))
        fail(Errc::BadAsset, "calibration ", source, ": field 'pitch' must be positive, got ",
             calibration.pitch);
    if (calibration.slope == 0.0)
        fail(Errc::BadAsset, "calibration ", source,
             ": field 'slope' must not be 0 (vertical lenticules have no slope value)");
    if (!(calibration.dpi > 0.0))
        fail(Errc::BadAsset, "calibration ", source, ": field 'DPI' must be positive, got ", calibration.dpi);
    if (!(calibration.viewConeDegrees > 0.0 && calibration.viewConeDegrees < 180.0))
        fail(Errc::BadAsset, "calibration ", source, ": field 'viewCone' must be in (0, 180) degrees, got ",
             calibration.viewConeDegrees);
    return calibration;
}

Calibration loadCalibration(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file)
        fail(Errc::BadAsset, "cannot open calibration ", path.string());
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad())
        fail(Errc::BadAsset, "cannot read calibration ", path.string());
    return parseCalibration(text.str(), path.string());
}

std::string calibrationJson(const Calibration& calibration) {
    json root;
    root["pitch"] = calibration.pitch;
    root["slope"] = calibration.slope;
    root["center"] = calibration.center;
    root["DPI"] = calibration.dpi;
    root["screenW"] = calibration.screenWidth;
    root["screenH"] = calibration.screenHeight;
    root["flipImageX"] = calibration.flipX ? 1 : 0;
    root["subpixelOrder"] = calibration.bgr ? "BGR" : "RGB";
    root["viewCone"] = calibration.viewConeDegrees;
    return root.dump(2) + "\n";
}

LenticularConstants lenticularConstants(const Calibration& calibration) {
    const double width = calibration.screenWidth;
    const double height = calibration.screenHeight;
    LenticularConstants constants;
    constants.pitch =
        calibration.pitch * width / calibration.dpi * std::cos(std::atan(1.0 / calibration.slope));
    constants.tilt = height / (width * calibration.slope);
    constants.subpixel = 1.0 / (3.0 * width);
    constants.centre = calibration.center;
    if (calibration.flipX) {
        constants.tilt = -constants.tilt;
        constants.subpixel = -constants.subpixel;
        constants.centre += 0.5;
    }
    return constants;
}

} // namespace lf::display
