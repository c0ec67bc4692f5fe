#include "Asset/Sidecar.hpp"

#include "Core/Error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace lf {

namespace {

using nlohmann::json;

const char* typeName(const json& value) {
    return value.type_name();
}

int integerField(const json& value, const char* name, const std::string& source) {
    if (!value.is_number_integer()) {
        fail(Errc::BadAsset, source, ": field '", name, "' must be an integer, got ", typeName(value));
    }
    const auto number = value.get<long long>();
    if (number < 1 || number > 1'000'000) {
        fail(Errc::BadAsset, source, ": field '", name, "' must be a positive view count, got ", number);
    }
    return int(number);
}

double numberField(const json& value, const char* name, const std::string& source) {
    if (!value.is_number()) {
        fail(Errc::BadAsset, source, ": field '", name, "' must be a number, got ", typeName(value));
    }
    return value.get<double>();
}

double positiveField(const json& value, const char* name, const std::string& source) {
    const double number = numberField(value, name, source);
    if (!(number > 0.0) || !std::isfinite(number)) {
        fail(Errc::BadAsset, source, ": field '", name, "' must be greater than 0, got ", number);
    }
    return number;
}

bool booleanField(const json& value, const char* name, const std::string& source) {
    if (!value.is_boolean()) {
        fail(Errc::BadAsset, source, ": field '", name, "' must be true or false, got ", typeName(value));
    }
    return value.get<bool>();
}

} // namespace

Sidecar parseSidecar(std::string_view text, const std::string& source) {
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& error) {
        fail(Errc::BadAsset, source, " is not valid JSON: ", error.what());
    }
    if (!document.is_object()) {
        fail(Errc::BadAsset, source, " must hold a JSON object, got ", typeName(document));
    }
    Sidecar sidecar;
    std::optional<float> focusMin, focusMax;
    for (const auto& [key, value] : document.items()) {
        if (key == "columns") {
            sidecar.columns = integerField(value, "columns", source);
        } else if (key == "rows") {
            sidecar.rows = integerField(value, "rows", source);
        } else if (key == "spacing_x") {
            sidecar.spacingX = positiveField(value, "spacing_x", source);
        } else if (key == "spacing_y") {
            sidecar.spacingY = positiveField(value, "spacing_y", source);
        } else if (key == "fov_x_deg") {
            const double degrees = numberField(value, "fov_x_deg", source);
            if (!(degrees > 0.0 && degrees < 180.0)) {
                fail(Errc::BadAsset, source, ": field 'fov_x_deg' must be between 0 and 180 degrees, got ",
                     degrees);
            }
            sidecar.fovX = degrees * std::numbers::pi / 180.0;
        } else if (key == "d0") {
            sidecar.d0 = numberField(value, "d0", source);
        } else if (key == "flip_columns") {
            sidecar.flipColumns = booleanField(value, "flip_columns", source);
        } else if (key == "flip_rows") {
            sidecar.flipRows = booleanField(value, "flip_rows", source);
        } else if (key == "focus_min") {
            focusMin = float(numberField(value, "focus_min", source));
        } else if (key == "focus_max") {
            focusMax = float(numberField(value, "focus_max", source));
        } else {
            fail(Errc::BadAsset, source, ": unknown field '", key,
                 "' (known: columns, rows, spacing_x, spacing_y, fov_x_deg, d0, flip_columns, flip_rows, "
                 "focus_min, focus_max)");
        }
    }
    if (focusMin.has_value() != focusMax.has_value()) {
        fail(Errc::BadAsset, source, ": fields 'focus_min' and 'focus_max' must be given together");
    }
    if (focusMin) {
        if (*focusMin > *focusMax) {
            fail(Errc::BadAsset, source, ": field 'focus_min' (", *focusMin,
                 ") is greater than 'focus_max' (", *focusMax, ")");
        }
        sidecar.focusRange = FocusRange{*focusMin, *focusMax};
    }
    return sidecar;
}

Sidecar readSidecar(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        fail(Errc::BadAsset, "cannot read ", file.string());
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseSidecar(text.str(), file.string());
}

std::string sidecarJson(const GridMetadata& grid) {
    // Insertion order keeps the file in the documented field order, so diffs stay readable.
    nlohmann::ordered_json document;
    document["columns"] = grid.columns;
    document["rows"] = grid.rows;
    document["spacing_x"] = grid.spacingX;
    document["spacing_y"] = grid.spacingY;
    if (grid.fovX > 0.0) {
        document["fov_x_deg"] = grid.fovX * 180.0 / std::numbers::pi;
    }
    document["d0"] = grid.d0;
    document["flip_columns"] = false;
    document["flip_rows"] = false;
    if (grid.focusRange) {
        document["focus_min"] = grid.focusRange->min;
        document["focus_max"] = grid.focusRange->max;
    }
    return document.dump(2) + "\n";
}

} // namespace lf
