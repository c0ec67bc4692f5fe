#pragma once
// The axes of a plot panel drawn on a PlotCanvas: data ranges, round tick values, the mapping from data to
// pixels, and the frame with its grid lines, tick labels, title and axis labels. Shared by the scatter plots
// of the tools and the line plots of the scene evaluation.
#include "Core/PlotCanvas.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lf {

struct PlotRange {
    double min = 0.0;
    double max = 1.0;
};

// The finite values' range with 8 % padding on each side (a range around the value when all are equal,
// [0, 1] when none is finite).
PlotRange paddedRange(std::span<const double> values);

// "Nice" tick positions (1, 2 or 5 times a power of ten) covering [min, max], about `count` of them.
std::vector<double> niceTicks(double min, double max, int count = 6);

// A tick's label with as many decimals as the tick step needs.
std::string tickText(double value, double step);

// The plot area of a panel `width` x `height` px whose top edge is at `top` on the canvas (margins leave
// room for the title, the tick labels and the axis labels), and the data ranges it shows.
struct PlotArea {
    int left = 0;
    int right = 0;
    int top = 0;
    int bottom = 0;
    PlotRange x;
    PlotRange y;

    double px(double value) const { return left + (value - x.min) / (x.max - x.min) * (right - left); }
    double py(double value) const { return bottom - (value - y.min) / (y.max - y.min) * (bottom - top); }
};
PlotArea panelArea(int top, int width, int height, PlotRange x, PlotRange y);

// Title above the area, grid lines and labels at the ticks, the two axes, and the axis labels.
void drawAxes(PlotCanvas& canvas, const PlotArea& area, std::string_view title, std::string_view xLabel,
              std::string_view yLabel);

} // namespace lf
