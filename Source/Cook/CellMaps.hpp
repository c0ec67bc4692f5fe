#pragma once
// The cooker's per-cell focus maps (docs/asset-format.md, "What a cell map means"): the focus map of the
// novel view at each cell centre, by the CPU reference renderer with cellMapSettings(). Each map
// is computed from its cell's four views alone (a 2 x 2 light field at the cell's place, with the grid's
// focus range or the automatic one fixed beforehand), which gives the same map as rendering the whole grid
// at the cell centre and lets a cook shard compute its cells without the other views.
#include "Asset/Lfa/LfaFormat.hpp"
#include "Codec/CodecTypes.hpp"
#include "Core/Grid.hpp"
#include "Core/Progress.hpp"
#include "Render/FocusSettings.hpp"

#include <array>
#include <cstdint>
#include <span>

namespace lf::cook {

// The focus range the maps scan: the grid's own, or the automatic range (thesis Alg. 4) from the four views
// of the central cell (`automaticRangeViews`), exactly as CpuRenderer::automaticRange computes it on the
// whole grid. Needs only those views loaded when the grid has no range.
FocusRange cellMapRange(const LightField& lightField);
std::array<std::uint32_t, 4> automaticRangeViews(const GridMetadata& grid);

// The four views (view order) of cell `cell` (r * (columns - 1) + c): (c, r), (c + 1, r), (c, r + 1), (c + 1,
// r + 1).
std::array<std::uint32_t, 4> cellCorners(const GridMetadata& grid, std::uint32_t cell);

// The cell whose map is the map stream's intra frame: the cell of the views' reference (the one it is the
// upper-left corner of, moved inside the grid on the right and bottom edges).
std::uint32_t referenceCell(const GridMetadata& grid, std::uint32_t referenceView);

// How the maps' 8-bit codes are coded (chosen by measurement, docs/benchmarks.md "Focus maps"): VP9 single-I
// at CRF kFocusMapCrf, full range, 4:2:0 (4:4:4 for an odd map size).
inline constexpr int kFocusMapCrf = 30;
codec::EncodeSettings focusMapEncodeSettings(int width, int height);

// The focus settings a cell map is rendered with: the renderer's defaults, but the node's 32 hypotheses.
FocusSettings cellMapSettings(int divisor);

// The map of one cell at 1 / `divisor` of the view size; only the cell's four views need be loaded.
ImageF cellFocusMap(const LightField& lightField, std::uint32_t cell, const FocusRange& range, int divisor);

// Every listed cell's map (progress after each), in the order given.
std::vector<ImageF> cellFocusMaps(const LightField& lightField, std::span<const std::uint32_t> cells,
                                  int divisor, const ProgressCallback& progress = {});

} // namespace lf::cook
