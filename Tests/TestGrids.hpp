#pragma once
// Grid metadata for tests: the size fields, everything else at its default (spacing 1, no range).
#include "Core/Grid.hpp"

namespace lf::test {

inline GridMetadata smallGrid(int columns, int rows, int width, int height) {
    GridMetadata grid;
    grid.columns = columns;
    grid.rows = rows;
    grid.width = width;
    grid.height = height;
    return grid;
}

} // namespace lf::test
