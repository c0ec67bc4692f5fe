#pragma once
// FocusSettings as the focus scan's constants (lf_shared.h ScanConstants): the one mapping the CPU
// reference and the GPU renderer share, so both scan with the same numbers.
#include "Core/Grid.hpp"
#include "Render/FocusSettings.hpp"
#include "lf_shared.h"

#include <array>
#include <span>

namespace lf {

// The constants of a scan of `range` over views of nativeWidth x nativeHeight px with `viewCount`
// dispersion views. levelSize is the full-resolution view size (a pass on the pyramid's coarse level sets
// its own).
// Whether the filter chain needs the scan's guide colours (the weighted median does).
bool needsGuide(const FocusSettings& settings);

// LF_SIDE_* of each dispersion view (dispersionViews' order: rows of 2 or of 4, top to bottom): the half-sets
// of occlusion-aware dispersion.
std::array<int, LF_MAX_VIEWS> viewSides(std::span<const WeightedView> views);

shader::ScanConstants scanConstants(const FocusSettings& settings, const FocusRange& range, int nativeWidth,
                                    int nativeHeight, int viewCount);

} // namespace lf
