#pragma once
// Small synthetic light fields with exact ground truth, shared by the renderer tests.
#include "Asset/SyntheticScene.hpp"
#include "Core/Grid.hpp"
#include "TestGrids.hpp"

namespace lf::test {

// 3 x 3 views of the layered scene (background d = −1, rectangles at 0.5 and 1.5), 64 x 64 px.
inline LightField layeredLightField(int width = 64, int height = 64) {
    GridMetadata grid = smallGrid(3, 3, width, height);
    grid.focusRange = FocusRange{-2.0f, 2.0f};
    return makeSyntheticLightField(layeredScene(width, height), grid);
}

} // namespace lf::test
