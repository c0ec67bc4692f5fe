#pragma once
// Line plots rasterised with PlotCanvas: one panel per quantity, stacked vertically, each with one or more
// series over a shared x axis (e.g. PSNR and GPU time along a camera path), and a legend. A non-finite value
// leaves a gap in its series.
#include "Core/Image.hpp"
#include "Core/PlotCanvas.hpp"

#include <span>
#include <string>
#include <vector>

namespace lf {

struct LineSeries {
    std::string name;
    PlotColour colour;
    std::vector<double> y; // one value per x of the panel
};

struct LinePanel {
    std::string title;
    std::string xLabel;
    std::string yLabel;
    std::vector<double> x;
    std::vector<LineSeries> series;
};

// Every panel `panelWidth` x `panelHeight` px; at least one panel.
ImageRGBA8 renderLinePanels(std::span<const LinePanel> panels, int panelWidth = 960, int panelHeight = 300);

} // namespace lf
