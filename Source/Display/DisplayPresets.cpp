#include "Display/DisplayPresets.hpp"

#include "Core/Error.hpp"

#include <array>

namespace lf::display {
namespace {

constexpr double kPortrait = 0.75;
constexpr double kLandscape = 1.77778; // 16:9 as the vendor writes it
constexpr double kTall = 0.5625;       // 9:16

constexpr QuiltLayout quilt(int width, int height, int columns, int rows, double aspect) {
    QuiltLayout layout;
    layout.columns = columns;
    layout.rows = rows;
    layout.width = width;
    layout.height = height;
    layout.aspect = aspect;
    return layout;
}

constexpr std::array kPresets{
    DisplayPreset{"portrait", "Looking Glass Portrait", quilt(3360, 3360, 8, 6, kPortrait), 40.0},
    DisplayPreset{"16", "Looking Glass 16\" (gen 2)", quilt(4096, 4096, 5, 9, kLandscape), 40.0},
    DisplayPreset{"32", "Looking Glass 32\" (gen 2)", quilt(8192, 8192, 5, 9, kLandscape), 40.0},
    DisplayPreset{"8k", "Looking Glass 8K (gen 1)", quilt(8192, 8192, 5, 9, kLandscape), 40.0},
    DisplayPreset{"65", "Looking Glass 65\"", quilt(8192, 8192, 8, 9, kLandscape), 40.0},
    DisplayPreset{"go", "Looking Glass Go", quilt(4092, 4092, 11, 6, kTall), 54.0},
    DisplayPreset{"16-portrait", "Looking Glass 16\" gen 3, portrait", quilt(5995, 6000, 11, 6, kTall), 50.0},
    DisplayPreset{"16-landscape", "Looking Glass 16\" gen 3, landscape", quilt(5999, 5999, 7, 7, kLandscape),
                  50.0},
    DisplayPreset{"32-portrait", "Looking Glass 32\" gen 3, portrait", quilt(8184, 8184, 11, 6, kTall), 54.0},
    DisplayPreset{"32-landscape", "Looking Glass 32\" gen 3, landscape", quilt(8190, 8190, 7, 7, kLandscape),
                  50.0},
};

} // namespace

std::span<const DisplayPreset> displayPresets() {
    return kPresets;
}

std::string presetNames() {
    std::string names;
    for (const DisplayPreset& preset : kPresets)
        names += (names.empty() ? "" : ", ") + std::string(preset.name);
    return names;
}

const DisplayPreset& findPreset(std::string_view name) {
    for (const DisplayPreset& preset : kPresets)
        if (preset.name == name)
            return preset;
    fail(Errc::InvalidArgument, "unknown display preset '", name, "' (presets: ", presetNames(), ")");
}

} // namespace lf::display
