#pragma once
// Scatter plots rasterised with PlotCanvas (their axes drawn by Core/PlotAxes.hpp, whose niceTicks the
// callers may use too): one panel per data set, stacked vertically; axes with ticks,
// labelled points, and the highlighted points (e.g. a Pareto front) drawn red and joined by a line.
#include "Core/Image.hpp"
#include "Core/PlotAxes.hpp"

#include <span>
#include <string>
#include <vector>

namespace lf {

struct ScatterPoint {
    double x = 0.0;
    double y = 0.0;
    std::string label;
    bool highlighted = false;
};

struct ScatterPanel {
    std::string title;
    std::string xLabel;
    std::string yLabel;
    std::vector<ScatterPoint> points; // non-finite coordinates are left out
};

// Every panel `panelWidth` x `panelHeight` px; at least one panel.
ImageRGBA8 renderScatterPanels(std::span<const ScatterPanel> panels, int panelWidth = 960,
                               int panelHeight = 540);

} // namespace lf
