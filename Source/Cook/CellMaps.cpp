#include "Cook/CellMaps.hpp"

#include "Core/Error.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/FocusRangeEstimate.hpp"

#include <algorithm>

namespace lf::cook {

namespace {

// The 2 x 2 light field of the views (c, r) .. (c + 1, r + 1), with the grid's camera: a novel view at
// (0.5, 0.5) in it is the novel view at (c + 0.5, r + 0.5) of the whole grid (the same four views at the
// same relative offsets).
LightField cellLightField(const LightField& lightField, int column, int row) {
    const GridMetadata& grid = lightField.grid;
    LightField cell;
    cell.grid = grid;
    cell.grid.columns = 2;
    cell.grid.rows = 2;
    for (int r = row; r <= row + 1; ++r) {
        for (int c = column; c <= column + 1; ++c) {
            const ImageRGBA8& view =
                lightField.views.at(std::size_t(r) * std::size_t(grid.columns) + std::size_t(c));
            if (view.width != grid.width || view.height != grid.height) {
                fail(Errc::InvalidArgument, "focus maps: view ", c, ",", r, " is not loaded");
            }
            cell.views.push_back(view);
        }
    }
    return cell;
}

std::uint32_t viewIndex(const GridMetadata& grid, int column, int row) {
    return std::uint32_t(row * grid.columns + column);
}

} // namespace

std::array<std::uint32_t, 4> automaticRangeViews(const GridMetadata& grid) {
    const CentralCell centre = centralCell(grid);
    const int column = int(centre.column); // the cell's lower corner
    const int row = int(centre.row);
    return cellCorners(grid, std::uint32_t(row * (grid.columns - 1) + column));
}

FocusRange cellMapRange(const LightField& lightField) {
    if (lightField.grid.focusRange) {
        return *lightField.grid.focusRange;
    }
    // centralCell() puts the novel position at the central cell's centre, which is (0.5, 0.5) of that
    // cell's own 2 x 2 light field: the same block costs, the same range.
    const CentralCell centre = centralCell(lightField.grid);
    return CpuRenderer(cellLightField(lightField, int(centre.column), int(centre.row))).automaticRange();
}

std::array<std::uint32_t, 4> cellCorners(const GridMetadata& grid, std::uint32_t cell) {
    const int cellColumns = grid.columns - 1;
    if (cell >= std::uint32_t(cellColumns * (grid.rows - 1))) {
        fail(Errc::InvalidArgument, "focus maps: cell ", cell, " is outside the ", cellColumns, " x ",
             grid.rows - 1, " cells");
    }
    const int column = int(cell) % cellColumns;
    const int row = int(cell) / cellColumns;
    return {viewIndex(grid, column, row), viewIndex(grid, column + 1, row), viewIndex(grid, column, row + 1),
            viewIndex(grid, column + 1, row + 1)};
}

std::uint32_t referenceCell(const GridMetadata& grid, std::uint32_t referenceView) {
    const int column = std::min(int(referenceView) % grid.columns, grid.columns - 2);
    const int row = std::min(int(referenceView) / grid.columns, grid.rows - 2);
    return std::uint32_t(row * (grid.columns - 1) + column);
}

codec::EncodeSettings focusMapEncodeSettings(int width, int height) {
    codec::EncodeSettings settings;
    settings.codec = codec::VideoCodec::Vp9;
    settings.scheme = codec::Scheme::SingleI;
    settings.crf = kFocusMapCrf;
    settings.chroma =
        width % 2 == 0 && height % 2 == 0 ? codec::ChromaFormat::Yuv420 : codec::ChromaFormat::Yuv444;
    settings.bitDepth = 8;
    settings.matrix = codec::YuvMatrix::Bt709;
    settings.range = codec::YuvRange::Full;
    return settings;
}

FocusSettings cellMapSettings(int divisor) {
    FocusSettings settings; // the defaults: what the node's live mode computes unless told otherwise
    // 32 hypotheses, not the renderer's 16 (issue 13): the maps stand in for the node's live scan, which
    // keeps 32 (NodeSettings::focus, and node::AssetOptions::cellMapSettings for maps the node computes), so
    // cooked assets keep their bytes and measured figures.
    settings.hypotheses = 32;
    settings.mapDivisor = divisor;
    validate(settings);
    return settings;
}

ImageF cellFocusMap(const LightField& lightField, std::uint32_t cell, const FocusRange& range, int divisor) {
    const GridMetadata& grid = lightField.grid;
    const std::array<std::uint32_t, 4> corners = cellCorners(grid, cell);
    LightField cellField = cellLightField(lightField, int(corners[0] % std::uint32_t(grid.columns)),
                                          int(corners[0] / std::uint32_t(grid.columns)));
    cellField.grid.focusRange = range;
    ImageF map = CpuRenderer(cellField).render({0.5f, 0.5f}, cellMapSettings(divisor)).focusMap;
    if (map.width == 1 && map.height == 1) { // a method with one focus for the whole view
        map = ImageF((grid.width + divisor - 1) / divisor, (grid.height + divisor - 1) / divisor, 1,
                     map.data[0]);
    }
    return map;
}

std::vector<ImageF> cellFocusMaps(const LightField& lightField, std::span<const std::uint32_t> cells,
                                  int divisor, const ProgressCallback& progress) {
    std::vector<ImageF> maps;
    if (cells.empty()) {
        return maps;
    }
    const FocusRange range = cellMapRange(lightField);
    reportProgress(progress, 0, int(cells.size()));
    for (const std::uint32_t cell : cells) {
        maps.push_back(cellFocusMap(lightField, cell, range, divisor));
        reportProgress(progress, int(maps.size()), int(cells.size()));
    }
    return maps;
}

} // namespace lf::cook
