#pragma once
// FocusSettings as the focus scan's constants (lf_shared.h ScanConstants): the one mapping the CPU
// reference and the GPU renderer share, so both scan with the same numbers.
#include "Render/FocusSettings.hpp"
#include "lf_shared.h"

namespace lf {

// The constants of a scan of `range` over views of nativeWidth x nativeHeight px with `viewCount`
// dispersion views. levelSize is the full-resolution view size (a pass on the pyramid's coarse level sets
// its own).
shader::ScanConstants scanConstants(const FocusSettings& settings, const FocusRange& range, int nativeWidth,
                                    int nativeHeight, int viewCount);

} // namespace lf
