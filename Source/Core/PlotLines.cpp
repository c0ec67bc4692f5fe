#include "Core/PlotLines.hpp"

#include "Core/PlotAxes.hpp"

#include <algorithm>
#include <cmath>

namespace lf {
namespace {

constexpr PlotColour kBackground{255, 255, 255};
constexpr PlotColour kInk{30, 30, 30};
constexpr std::size_t kDotsUpTo = 48; // points are marked when a series has at most this many

void drawPanel(PlotCanvas& canvas, const LinePanel& panel, int top, int width, int height) {
    std::vector<double> ys;
    for (const LineSeries& series : panel.series)
        ys.insert(ys.end(), series.y.begin(), series.y.end());
    const PlotArea area = panelArea(top, width, height, paddedRange(panel.x), paddedRange(ys));
    drawAxes(canvas, area, panel.title, panel.xLabel, panel.yLabel);
    int legendRight = area.right;
    for (auto it = panel.series.rbegin(); it != panel.series.rend(); ++it) {
        const LineSeries& series = *it;
        const std::size_t count = std::min(series.y.size(), panel.x.size());
        for (std::size_t i = 0; i < count; ++i) {
            if (!std::isfinite(series.y[i]) || !std::isfinite(panel.x[i]))
                continue;
            if (i > 0 && std::isfinite(series.y[i - 1]) && std::isfinite(panel.x[i - 1]))
                canvas.line(area.px(panel.x[i - 1]), area.py(series.y[i - 1]), area.px(panel.x[i]),
                            area.py(series.y[i]), series.colour, 2);
            if (count <= kDotsUpTo)
                canvas.dot(area.px(panel.x[i]), area.py(series.y[i]), 3, series.colour);
        }
        // The legend, right to left along the title line: a short stroke and the series' name.
        const int textWidth = PlotCanvas::textWidth(series.name);
        canvas.text(legendRight - textWidth, top + 13, series.name, kInk);
        canvas.line(legendRight - textWidth - 22, top + 17, legendRight - textWidth - 6, top + 17,
                    series.colour, 3);
        legendRight -= textWidth + 40;
    }
}

} // namespace

ImageRGBA8 renderLinePanels(std::span<const LinePanel> panels, int panelWidth, int panelHeight) {
    PlotCanvas canvas(panelWidth, panelHeight * std::max<int>(1, int(panels.size())), kBackground);
    for (std::size_t i = 0; i < panels.size(); ++i)
        drawPanel(canvas, panels[i], int(i) * panelHeight, panelWidth, panelHeight);
    return canvas.image();
}

} // namespace lf
