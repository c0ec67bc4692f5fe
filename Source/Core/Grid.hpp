#pragma once
// Grid geometry shared by every module (DESIGN.md §2-3). A light field is S columns x T rows of
// views; view (c, r) sits at ((c - (S-1)/2)·Δx, -(r - (T-1)/2)·Δy, 0) in asset space, so column +1
// moves the camera right and row +1 moves it down. Loaders reorder views into this convention
// (flipColumns / flipRows record that the source was stored the other way round).
//
// The focus value is the disparity d: the shift in native pixels of a scene point between two
// views one column apart. Positive d is nearer than the zero-disparity plane.
#include "Core/Image.hpp"

#include <array>
#include <optional>
#include <vector>

namespace lf {

struct FocusRange {
    float min = 0.0f; // disparity, px per column step
    float max = 0.0f;
    bool operator==(const FocusRange&) const = default;
};

struct GridMetadata {
    int columns = 0;       // S
    int rows = 0;          // T
    int width = 0;         // W, px
    int height = 0;        // H, px
    double spacingX = 1.0; // Δx, metres between adjacent columns
    double spacingY = 1.0; // Δy, metres between adjacent rows
    double fovX = 0.0;     // horizontal field of view, radians; 0 when unknown
    double d0 = 0.0;       // zero-disparity offset, px: d0 = Δx·fx / z0
    bool flipColumns = false;
    bool flipRows = false;
    std::optional<FocusRange> focusRange; // the asset's known range, if any

    // ρ: vertical shift per row step relative to the horizontal shift per column step.
    // Square pixels: ρ = (Δy·fy)/(Δx·fx) = Δy/Δx.
    double rowRatio() const { return spacingY / spacingX; }
    // fx = W / (2 tan(fovx / 2)); 0 when the field of view is unknown.
    double focalLengthX() const;
    // z = Δx·fx / (d + d0); 0 when the field of view is unknown.
    double depthFromDisparity(double d) const;
    // d = Δx·fx / z − d0, the inverse; z = 0 (no geometry: infinitely far) gives −d0. 0 when fx is unknown.
    double disparityFromDepth(double z) const;
    int viewCount() const { return columns * rows; }
};

// One grid view and its weight in a shift-sum.
struct WeightedView {
    int column = 0;
    int row = 0;
    float weight = 0.0f;
};

// The four corners of the grid cell that contains (c*, r*), with bilinear weights. On a grid line or
// exactly on a view it still picks a cell of four distinct views (DESIGN §2). Needs a grid of at
// least 2 x 2. Positions outside the grid are clamped onto it.
std::array<WeightedView, 4> nearestFourViews(const GridMetadata& grid, float column, float row);

// The 4 x 4 views around the cell of (c*, r*) (clamped inside the grid when it is smaller, so views
// may repeat on grids under 4 x 4), weights uniform. Used for dispersion with 16 views.
std::array<WeightedView, 16> nearestSixteenViews(const GridMetadata& grid, float column, float row);

// The 4 or 16 nearest views above, as a list: the views a focus scan measures dispersion over.
std::vector<WeightedView> dispersionViews(const GridMetadata& grid, float column, float row, int count);

struct LightField {
    GridMetadata grid;
    std::vector<ImageRGBA8> views; // row-major: index = row * columns + column

    const ImageRGBA8& view(int column, int row) const {
        return views[std::size_t(row) * grid.columns + column];
    }
};

// The sub-grid of the views whose column and row are multiples of `stride` (the evaluation
// protocol's inputs). Spacing, d0 and focus range are scaled so that disparities stay per sub-grid
// column step.
LightField subGrid(const LightField& lightField, int stride);

} // namespace lf
