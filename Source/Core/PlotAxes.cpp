#include "Core/PlotAxes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lf {
namespace {

constexpr PlotColour kInk{30, 30, 30};
constexpr PlotColour kGrid{225, 225, 225};

// Margins around the plot area of a panel, px.
constexpr int kLeft = 70;
constexpr int kRight = 30;
constexpr int kTop = 36;
constexpr int kBottom = 48;

} // namespace

PlotRange paddedRange(std::span<const double> values) {
    std::vector<double> finite;
    for (const double v : values)
        if (std::isfinite(v))
            finite.push_back(v);
    if (finite.empty())
        return {};
    const double min = *std::min_element(finite.begin(), finite.end());
    const double max = *std::max_element(finite.begin(), finite.end());
    const double span = max - min;
    const double pad = span > 0.0 ? 0.08 * span : std::max(0.5, std::abs(min) * 0.05);
    return {min - pad, max + pad};
}

std::vector<double> niceTicks(double min, double max, int count) {
    std::vector<double> ticks;
    if (!(max > min) || count < 1)
        return ticks;
    const double rough = (max - min) / double(count);
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    double step = power;
    for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
        step = factor * power;
        if (step >= rough)
            break;
    }
    for (double t = std::ceil(min / step) * step; t <= max + 1e-9 * step; t += step)
        ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    return ticks;
}

std::string tickText(double value, double step) {
    const int decimals = std::clamp(int(std::ceil(-std::log10(step))), 0, 6);
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
    return buffer;
}

PlotArea panelArea(int top, int width, int height, PlotRange x, PlotRange y) {
    return {kLeft, width - kRight, top + kTop, top + height - kBottom, x, y};
}

void drawAxes(PlotCanvas& canvas, const PlotArea& area, std::string_view title, std::string_view xLabel,
              std::string_view yLabel) {
    canvas.text(area.left, area.top - kTop + 10, title, kInk, 2);
    const std::vector<double> xTicks = niceTicks(area.x.min, area.x.max);
    const std::vector<double> yTicks = niceTicks(area.y.min, area.y.max);
    const double xStep = xTicks.size() > 1 ? xTicks[1] - xTicks[0] : 1.0;
    const double yStep = yTicks.size() > 1 ? yTicks[1] - yTicks[0] : 1.0;
    for (const double t : xTicks) {
        const double x = area.px(t);
        canvas.line(x, area.top, x, area.bottom, kGrid);
        const std::string label = tickText(t, xStep);
        canvas.text(int(x) - PlotCanvas::textWidth(label) / 2, area.bottom + 6, label, kInk);
    }
    for (const double t : yTicks) {
        const double y = area.py(t);
        canvas.line(area.left, y, area.right, y, kGrid);
        const std::string label = tickText(t, yStep);
        canvas.text(area.left - 6 - PlotCanvas::textWidth(label), int(y) - 4, label, kInk);
    }
    canvas.line(area.left, area.top, area.left, area.bottom, kInk);
    canvas.line(area.left, area.bottom, area.right, area.bottom, kInk);
    canvas.text((area.left + area.right - PlotCanvas::textWidth(xLabel)) / 2, area.bottom + 24, xLabel, kInk);
    canvas.textUp(8, (area.top + area.bottom + PlotCanvas::textWidth(yLabel)) / 2, yLabel, kInk);
}

} // namespace lf
