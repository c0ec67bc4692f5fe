#include "Core/PlotScatter.hpp"

#include "Core/PlotCanvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lf {

namespace {

constexpr PlotColour kBackground{255, 255, 255};
constexpr PlotColour kInk{30, 30, 30};
constexpr PlotColour kGrid{225, 225, 225};
constexpr PlotColour kPoint{70, 110, 180};
constexpr PlotColour kFront{210, 40, 40};

// Margins around the plot area of a panel, px.
constexpr int kLeft = 70;
constexpr int kRight = 30;
constexpr int kTop = 36;
constexpr int kBottom = 48;

struct Range {
    double min = 0.0;
    double max = 1.0;
};

Range paddedRange(const std::vector<double>& values) {
    Range range;
    if (values.empty()) {
        return range;
    }
    range.min = *std::min_element(values.begin(), values.end());
    range.max = *std::max_element(values.begin(), values.end());
    const double span = range.max - range.min;
    const double pad = span > 0.0 ? 0.08 * span : std::max(0.5, std::abs(range.min) * 0.05);
    return {range.min - pad, range.max + pad};
}

std::string tickText(double value, double step) {
    const int decimals = std::clamp(int(std::ceil(-std::log10(step))), 0, 6);
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
    return buffer;
}

void drawPanel(PlotCanvas& canvas, const ScatterPanel& panel, int top, int width, int height) {
    std::vector<const ScatterPoint*> points;
    std::vector<double> xs;
    std::vector<double> ys;
    for (const ScatterPoint& p : panel.points) {
        if (std::isfinite(p.x) && std::isfinite(p.y)) {
            points.push_back(&p);
            xs.push_back(p.x);
            ys.push_back(p.y);
        }
    }
    const Range xr = paddedRange(xs);
    const Range yr = paddedRange(ys);
    const int left = kLeft;
    const int right = width - kRight;
    const int plotTop = top + kTop;
    const int plotBottom = top + height - kBottom;
    const auto px = [&](double x) {
        return left + (x - xr.min) / (xr.max - xr.min) * (right - left);
    };
    const auto py = [&](double y) {
        return plotBottom - (y - yr.min) / (yr.max - yr.min) * (plotBottom - plotTop);
    };

    canvas.text(left, top + 10, panel.title, kInk, 2);
    const std::vector<double> xTicks = niceTicks(xr.min, xr.max);
    const std::vector<double> yTicks = niceTicks(yr.min, yr.max);
    const double xStep = xTicks.size() > 1 ? xTicks[1] - xTicks[0] : 1.0;
    const double yStep = yTicks.size() > 1 ? yTicks[1] - yTicks[0] : 1.0;
    for (const double t : xTicks) {
        const double x = px(t);
        canvas.line(x, plotTop, x, plotBottom, kGrid);
        const std::string label = tickText(t, xStep);
        canvas.text(int(x) - PlotCanvas::textWidth(label) / 2, plotBottom + 6, label, kInk);
    }
    for (const double t : yTicks) {
        const double y = py(t);
        canvas.line(left, y, right, y, kGrid);
        const std::string label = tickText(t, yStep);
        canvas.text(left - 6 - PlotCanvas::textWidth(label), int(y) - 4, label, kInk);
    }
    canvas.line(left, plotTop, left, plotBottom, kInk);
    canvas.line(left, plotBottom, right, plotBottom, kInk);
    canvas.text((left + right - PlotCanvas::textWidth(panel.xLabel)) / 2, plotBottom + 24, panel.xLabel,
                kInk);
    canvas.textUp(8, (plotTop + plotBottom + PlotCanvas::textWidth(panel.yLabel)) / 2, panel.yLabel, kInk);

    std::vector<const ScatterPoint*> front;
    for (const ScatterPoint* p : points) {
        if (p->highlighted) {
            front.push_back(p);
        }
    }
    std::sort(front.begin(), front.end(),
              [](const ScatterPoint* a, const ScatterPoint* b) { return a->x < b->x; });
    for (std::size_t i = 1; i < front.size(); ++i) {
        canvas.line(px(front[i - 1]->x), py(front[i - 1]->y), px(front[i]->x), py(front[i]->y), kFront, 2);
    }
    struct Box {
        int x0, y0, x1, y1;
    };
    std::vector<Box> placed;
    const auto overlaps = [&](const Box& b) {
        return std::any_of(placed.begin(), placed.end(), [&](const Box& o) {
            return b.x0 <= o.x1 && o.x0 <= b.x1 && b.y0 <= o.y1 && o.y0 <= b.y1;
        });
    };
    for (const ScatterPoint* p : points) {
        const PlotColour colour = p->highlighted ? kFront : kPoint;
        canvas.dot(px(p->x), py(p->y), 4, colour);
        if (p->highlighted) {
            canvas.ring(px(p->x), py(p->y), 7, kFront);
        }
        // Labels right of the point, or left of it near the right edge.
        const int textWidth = PlotCanvas::textWidth(p->label);
        const int lx =
            px(p->x) + 10 + textWidth < width - 4 ? int(px(p->x)) + 10 : int(px(p->x)) - 10 - textWidth;
        // Shifted up or down a line at a time until it clears the labels already placed.
        int ly = int(py(p->y)) - 4;
        for (const int shift : {0, 10, -10, 20, -20, 30, -30}) {
            const Box box{lx, ly + shift, lx + textWidth, ly + shift + PlotCanvas::textHeight()};
            if (!overlaps(box) || shift == -30) {
                ly += shift;
                placed.push_back(box);
                break;
            }
        }
        canvas.text(lx, ly, p->label, kInk);
    }
    const std::string legend = "red: Pareto front";
    canvas.dot(right - PlotCanvas::textWidth(legend) - 14, top + 17, 4, kFront);
    canvas.text(right - PlotCanvas::textWidth(legend), top + 13, legend, kInk);
}

} // namespace

std::vector<double> niceTicks(double min, double max, int count) {
    std::vector<double> ticks;
    if (!(max > min) || count < 1) {
        return ticks;
    }
    const double rough = (max - min) / double(count);
    const double power = std::pow(10.0, std::floor(std::log10(rough)));
    double step = power;
    for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
        step = factor * power;
        if (step >= rough) {
            break;
        }
    }
    for (double t = std::ceil(min / step) * step; t <= max + 1e-9 * step; t += step) {
        ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    }
    return ticks;
}

ImageRGBA8 renderScatterPanels(std::span<const ScatterPanel> panels, int panelWidth, int panelHeight) {
    PlotCanvas canvas(panelWidth, panelHeight * std::max<int>(1, int(panels.size())), kBackground);
    for (std::size_t i = 0; i < panels.size(); ++i) {
        drawPanel(canvas, panels[i], int(i) * panelHeight, panelWidth, panelHeight);
    }
    return canvas.image();
}

} // namespace lf
