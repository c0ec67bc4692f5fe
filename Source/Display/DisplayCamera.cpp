#include "Display/DisplayCamera.hpp"

#include "Core/Error.hpp"

#include <cmath>
#include <numbers>

namespace lf::display {

void validate(const DisplayCameraSettings& settings, const GridMetadata& grid) {
    if (!(settings.viewConeDegrees > 0.0 && settings.viewConeDegrees < 180.0))
        fail(Errc::InvalidArgument, "view cone ", settings.viewConeDegrees, " degrees is not in (0, 180)");
    if (!(settings.baseline > 0.0f && settings.baseline <= 1.0f))
        fail(Errc::InvalidArgument, "baseline ", settings.baseline,
             " is not a fraction of the grid's width in (0, 1]");
    if (grid.columns < 2)
        fail(Errc::InvalidArgument, "the grid has ", grid.columns,
             " column; views along a row need at least 2");
    if (settings.row && !(*settings.row >= 0.0f && *settings.row <= float(grid.rows - 1)))
        fail(Errc::InvalidArgument, "row ", *settings.row, " is outside the grid's rows 0..", grid.rows - 1);
}

std::vector<DisplayView> displayViews(const GridMetadata& grid, int viewCount,
                                      const DisplayCameraSettings& settings) {
    validate(settings, grid);
    if (viewCount < 1)
        fail(Errc::InvalidArgument, "a display needs at least one view, got ", viewCount);
    const double centre = double(grid.columns - 1) / 2.0;
    const double halfSpan = double(settings.baseline) * centre;
    const double halfCone = settings.viewConeDegrees * std::numbers::pi / 360.0;
    const float row = settings.row.value_or(float(grid.rows - 1) / 2.0f);
    std::vector<DisplayView> views;
    views.reserve(std::size_t(viewCount));
    for (int i = 0; i < viewCount; ++i) {
        const double angle =
            viewCount == 1 ? 0.0 : (double(i) / double(viewCount - 1) - 0.5) * 2.0 * halfCone;
        const double offset = std::tan(angle) / std::tan(halfCone) * halfSpan;
        DisplayView view;
        view.columnOffset = float(offset);
        view.at = {float(centre + offset), row};
        views.push_back(view);
    }
    return views;
}

float meanViewSpacing(const std::vector<DisplayView>& views) {
    if (views.size() < 2)
        return 0.0f;
    return (views.back().columnOffset - views.front().columnOffset) / float(views.size() - 1);
}

std::optional<double> baselineConeDegrees(const GridMetadata& grid, const std::vector<DisplayView>& views,
                                          float zeroParallax) {
    const double depth = grid.depthFromDisparity(zeroParallax);
    if (grid.fovX <= 0.0 || !(depth > 0.0) || !std::isfinite(depth) || views.empty())
        return std::nullopt;
    const double halfWidth = double(views.back().columnOffset) * grid.spacingX;
    return 2.0 * std::atan(halfWidth / depth) * 180.0 / std::numbers::pi;
}

} // namespace lf::display
