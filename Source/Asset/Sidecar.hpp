#pragma once
// lightfield.json, the optional metadata file beside a folder's views (fields in docs/datasets.md).
// Every field is optional; unknown fields and wrong types are errors, because a misspelt
// "flip_colums" silently ignored would render a mirrored light field.
#include "Core/Grid.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace lf {

inline constexpr const char* kSidecarFileName = "lightfield.json";

struct Sidecar {
    std::optional<int> columns;
    std::optional<int> rows;
    std::optional<double> spacingX; // metres
    std::optional<double> spacingY;
    std::optional<double> fovX; // radians (the file stores degrees)
    std::optional<double> d0;   // px
    std::optional<bool> flipColumns;
    std::optional<bool> flipRows;
    std::optional<FocusRange> focusRange; // focus_min and focus_max, always together
};

// `source` names the file in error messages.
Sidecar parseSidecar(std::string_view text, const std::string& source);
Sidecar readSidecar(const std::filesystem::path& file);

// The sidecar describing `grid`, with views stored in the DESIGN convention (so no flips).
std::string sidecarJson(const GridMetadata& grid);

} // namespace lf
