#include "Core/PlotScatter.hpp"

#include "Core/PlotAxes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lf {

namespace {

constexpr PlotColour kBackground{255, 255, 255};
constexpr PlotColour kInk{30, 30, 30};
constexpr PlotColour kPoint{70, 110, 180};
constexpr PlotColour kFront{210, 40, 40};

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
    const PlotArea area = panelArea(top, width, height, paddedRange(xs), paddedRange(ys));
    const auto px = [&](double x) {
        return area.px(x);
    };
    const auto py = [&](double y) {
        return area.py(y);
    };
    drawAxes(canvas, area, panel.title, panel.xLabel, panel.yLabel);
    const int right = area.right;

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

ImageRGBA8 renderScatterPanels(std::span<const ScatterPanel> panels, int panelWidth, int panelHeight) {
    PlotCanvas canvas(panelWidth, panelHeight * std::max<int>(1, int(panels.size())), kBackground);
    for (std::size_t i = 0; i < panels.size(); ++i) {
        drawPanel(canvas, panels[i], int(i) * panelHeight, panelWidth, panelHeight);
    }
    return canvas.image();
}

} // namespace lf
