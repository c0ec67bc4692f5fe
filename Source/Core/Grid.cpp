#include "Core/Grid.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

double GridMetadata::focalLengthX() const {
    if (fovX <= 0.0) {
        return 0.0;
    }
    return double(width) / (2.0 * std::tan(fovX / 2.0));
}

double GridMetadata::depthFromDisparity(double d) const {
    const double fx = focalLengthX();
    if (fx == 0.0 || d + d0 == 0.0) {
        return 0.0;
    }
    return spacingX * fx / (d + d0);
}

double GridMetadata::disparityFromDepth(double z) const {
    const double fx = focalLengthX();
    if (fx == 0.0) {
        return 0.0;
    }
    return (z > 0.0 ? spacingX * fx / z : 0.0) - d0;
}

namespace {

// Lower corner index and fraction along one axis. Positions exactly on the last line use the last
// cell, so the four corners stay distinct.
void cellAlong(float position, int count, int& lower, float& fraction) {
    const float clamped = std::clamp(position, 0.0f, float(count - 1));
    lower = std::min(int(std::floor(clamped)), count - 2);
    fraction = clamped - float(lower);
}

} // namespace

std::array<WeightedView, 4> nearestFourViews(const GridMetadata& grid, float column, float row) {
    if (grid.columns < 2 || grid.rows < 2) {
        fail(Errc::InvalidArgument, "a grid of ", grid.columns, " x ", grid.rows,
             " views has no cell of four views (needs 2 x 2)");
    }
    int c0 = 0, r0 = 0;
    float fc = 0, fr = 0;
    cellAlong(column, grid.columns, c0, fc);
    cellAlong(row, grid.rows, r0, fr);
    return {{
        {c0, r0, (1 - fc) * (1 - fr)},
        {c0 + 1, r0, fc * (1 - fr)},
        {c0, r0 + 1, (1 - fc) * fr},
        {c0 + 1, r0 + 1, fc * fr},
    }};
}

std::array<WeightedView, 16> nearestSixteenViews(const GridMetadata& grid, float column, float row) {
    const auto four = nearestFourViews(grid, column, row);
    std::array<WeightedView, 16> views{};
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            const int c = std::clamp(four[0].column - 1 + i, 0, grid.columns - 1);
            const int r = std::clamp(four[0].row - 1 + j, 0, grid.rows - 1);
            views[std::size_t(j * 4 + i)] = {c, r, 1.0f / 16.0f};
        }
    }
    return views;
}

std::vector<WeightedView> dispersionViews(const GridMetadata& grid, float column, float row, int count) {
    if (count == 16) {
        const auto views = nearestSixteenViews(grid, column, row);
        return {views.begin(), views.end()};
    }
    if (count != 4) {
        fail(Errc::InvalidArgument, "dispersion views must be 4 or 16, got ", count);
    }
    const auto views = nearestFourViews(grid, column, row);
    return {views.begin(), views.end()};
}

LightField subGrid(const LightField& lightField, int stride) {
    const GridMetadata& full = lightField.grid;
    if (stride < 1) {
        fail(Errc::InvalidArgument, "stride must be at least 1, got ", stride);
    }
    LightField result;
    result.grid = full;
    result.grid.columns = (full.columns - 1) / stride + 1;
    result.grid.rows = (full.rows - 1) / stride + 1;
    if (result.grid.columns < 2 || result.grid.rows < 2) {
        fail(Errc::InvalidArgument, "stride ", stride, " leaves fewer than 2 x 2 views of the ", full.columns,
             " x ", full.rows, " grid");
    }
    result.grid.spacingX = full.spacingX * stride;
    result.grid.spacingY = full.spacingY * stride;
    result.grid.d0 = full.d0 * stride;
    if (full.focusRange) {
        result.grid.focusRange =
            FocusRange{full.focusRange->min * float(stride), full.focusRange->max * float(stride)};
    }
    for (int r = 0; r < result.grid.rows; ++r) {
        for (int c = 0; c < result.grid.columns; ++c) {
            result.views.push_back(lightField.view(c * stride, r * stride));
        }
    }
    return result;
}

} // namespace lf
