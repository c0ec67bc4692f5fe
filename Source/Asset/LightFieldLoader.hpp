#pragma once
// Loading a light field from a folder of view images (namings and metadata in docs/datasets.md).
#include "Core/Grid.hpp"
#include "Core/Progress.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

namespace lf {

// Overrides that win over lightfield.json and parameters.cfg. Unset fields leave the folder's own
// metadata (or the naming scheme's default) in place.
struct LoadOptions {
    std::optional<bool> flipColumns; // the source stores columns right to left
    std::optional<bool> flipRows;    // the source stores rows bottom to top
    std::optional<FocusRange> focusRange;
    std::optional<double> spacingX; // metres
    std::optional<double> spacingY;
    std::optional<double> fovX; // radians
    std::optional<double> d0;   // px
    ProgressCallback progress;  // called after each decoded view (and once with 0 before the first)
    // When set, only the views it accepts (grid position in the DESIGN order) are read and decoded; the
    // others stay empty and their files need not exist, so a job that needs a few views (a cook shard)
    // depends on those files only. The grid size comes from lightfield.json or parameters.cfg, else from the
    // largest row and column named by the files present (names that carry both, e.g. Stanford's); HCI camera
    // numbers cannot tell it, so such a folder without either sidecar is refused.
    std::function<bool(int column, int row)> onlyViews;
    // When set, receives every file the loader read (views, sidecars), for a build's dependency file.
    std::vector<std::filesystem::path>* filesRead = nullptr;
};

// Finds the views by their names, validates the whole folder before decoding anything big, then
// decodes every view to RGBA8 in the DESIGN order (flips applied, flags set). Throws lf::Error, one
// line naming the folder, file or field, for any problem.
LightField loadLightField(const std::filesystem::path& folder, const LoadOptions& options = {});

// The grid the folder describes (size, view size, camera, flips), as loadLightField would give it, without
// decoding any view: the view size is read from the header of one view file present.
GridMetadata loadGridMetadata(const std::filesystem::path& folder, const LoadOptions& options = {});

// Refusal limits: real grids are far smaller, and a mistaken folder must not exhaust memory.
inline constexpr int kMaxGridSide = 64;
inline constexpr int kMinGridSide = 2;
inline constexpr unsigned long long kMaxDecodedBytes = 8ull << 30;

} // namespace lf
