#pragma once
// The lines of `lightfield info` that describe a grid's views and camera, the same for a folder and an
// .lfa asset: view size, spacing and row ratio, field of view, d0, focus range.
#include "Core/Grid.hpp"

namespace lf::tools {

void printCameraMetadata(const GridMetadata& grid);

} // namespace lf::tools
