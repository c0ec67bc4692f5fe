#pragma once
// Each view's own depth in a light field folder (docs/datasets.md "Per-view depth"): `depth/{row}_{col}.pfm`
// inside the folder, one per grid view, named by the view's grid position in the DESIGN order (column +1 =
// camera right, row +1 = camera down; after the folder's flips), each a 1-channel PFM at the views' size
// holding the depth along −Z in metres, 0 where the view saw no geometry. `lightfield capture` writes it
// (docs/capture.md); the node reads it as disparity (Core/ViewDisparity.hpp) through the folder's source.
#include "Core/Grid.hpp"
#include "Core/Image.hpp"
#include "Core/ViewDisparity.hpp"

#include <filesystem>
#include <optional>
#include <span>
#include <vector>

namespace lf {

inline constexpr const char* kViewDepthFolderName = "depth";

// `folder`/depth/{row}_{col}.pfm.
std::filesystem::path viewDepthFile(const std::filesystem::path& folder, int column, int row);

// Writes one depth map per view (index r·S + c, metres, 0 = no geometry, each W x H x 1) into
// `folder`/depth/, atomically file by file, and removes {row}_{col}.pfm files there outside the grid (an
// earlier, larger grid's). Throws lf::Error for a count, size or value the reader would refuse.
void writeFolderViewDepth(const std::filesystem::path& folder, const GridMetadata& grid,
                          std::span<const ImageF> depths);

// The folder's per-view depth as disparity in the grid's units (d = Δx·fx / z − d0, −d0 where the depth is
// 0), at the views' size (divisor 1); nothing when the folder holds no depth/{row}_{col}.pfm. Throws
// lf::Error naming the file for a missing map when others exist, a map outside the grid, a wrong size or
// channel count, a depth that is negative or not finite, an unreadable PFM, or a grid without the field of
// view the conversion needs. `filesRead` (optional) receives every file read, for a build's dependency file.
std::optional<ViewDisparityMaps>
readFolderViewDisparity(const std::filesystem::path& folder, const GridMetadata& grid,
                        std::vector<std::filesystem::path>* filesRead = nullptr);

} // namespace lf
