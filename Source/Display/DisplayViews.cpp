#include "Display/DisplayViews.hpp"

#include "Core/Error.hpp"

#include <cmath>

namespace lf::display {

DisplayViewSet renderDisplayViews(Renderer& renderer, const GridMetadata& grid, int viewCount,
                                  const DisplayCameraSettings& cameras, const FocusSettings& settings,
                                  const ProgressCallback& progress) {
    DisplayViewSet set;
    set.views = displayViews(grid, viewCount, cameras);
    int centreIndex = -1;
    for (int i = 0; i < viewCount; ++i)
        if (set.views[std::size_t(i)].columnOffset == 0.0f)
            centreIndex = i;
    const int total = viewCount + (centreIndex < 0 ? 1 : 0);
    reportProgress(progress, 0, total);
    auto render = [&](const NovelView& at) {
        RenderResult result = renderer.render(at, settings);
        set.rendererMs += result.timings.totalMs();
        set.range = result.range;
        return result;
    };
    for (int i = 0; i < viewCount; ++i) {
        RenderResult result = render(set.views[std::size_t(i)].at);
        set.images.push_back(toRGBA8(result.colour));
        if (i == centreIndex)
            set.centreFocusMap = std::move(result.focusMap);
        reportProgress(progress, i + 1, total);
    }
    if (centreIndex < 0) {
        const NovelView centre{float(grid.columns - 1) / 2.0f, set.views.front().at.row};
        set.centreFocusMap = render(centre).focusMap;
        reportProgress(progress, total, total);
    }
    return set;
}

std::vector<float> zeroParallaxShifts(const std::vector<DisplayView>& views, float zeroParallax) {
    std::vector<float> shifts;
    shifts.reserve(views.size());
    for (const DisplayView& view : views)
        shifts.push_back(zeroParallaxShift(view, zeroParallax));
    return shifts;
}

ImageRGBA8 quiltAt(const DisplayViewSet& set, const QuiltLayout& layout, TileFit fit, float zeroParallax) {
    return composeQuilt(set.images, zeroParallaxShifts(set.views, zeroParallax), layout, fit);
}

float ghostPixelsPerDisparity(const std::vector<DisplayView>& views, const QuiltLayout& layout,
                              const GridMetadata& grid, TileFit fit) {
    return meanViewSpacing(views) * tilePixelsPerViewPixel(layout, grid.width, grid.height, fit);
}

} // namespace lf::display
