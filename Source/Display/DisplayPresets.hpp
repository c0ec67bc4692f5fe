#pragma once
// Quilt presets of the common Looking Glass devices (DESIGN §7's table, from the vendor's public
// documentation): quilt size, columns x rows, the view aspect and the view cone.
#include "Display/QuiltLayout.hpp"

#include <span>
#include <string>
#include <string_view>

namespace lf::display {

struct DisplayPreset {
    std::string_view name;   // the --preset spelling
    std::string_view device; // what it is for
    QuiltLayout layout;
    double viewConeDegrees = 40.0;
};

// Every preset, in the table's order.
std::span<const DisplayPreset> displayPresets();
// The preset named `name`; lf::Error listing the valid names when there is none.
const DisplayPreset& findPreset(std::string_view name);
// "portrait, 16, 32, ..." for help texts and errors.
std::string presetNames();

} // namespace lf::display
