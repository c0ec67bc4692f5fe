#include "Node/ViewSelection.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace lf::node {

namespace {

std::vector<int> allViews(const GridMetadata& grid) {
    std::vector<int> views(std::size_t(grid.viewCount()));
    for (int i = 0; i < grid.viewCount(); ++i)
        views[std::size_t(i)] = i;
    return views;
}

} // namespace

std::vector<int> viewsForRect(const GridMetadata& grid, const glm::mat4& clipToAsset,
                              const glm::vec3& cameraAsset, const ScreenRect& rect,
                              const ScreenRect& viewport) {
    const float xs[2] = {float(rect.x), float(rect.x + rect.width)};
    const float ys[2] = {float(rect.y), float(rect.y + rect.height)};
    float c0 = INFINITY, r0 = INFINITY, c1 = -INFINITY, r1 = -INFINITY;
    int entering = 0;
    for (float px : xs) {
        for (float py : ys) {
            const glm::vec2 ndc((px - float(viewport.x)) / float(viewport.width) * 2.0f - 1.0f,
                                (py - float(viewport.y)) / float(viewport.height) * 2.0f - 1.0f);
            const glm::vec4 q = clipToAsset * glm::vec4(ndc, 0.5f, 1.0f);
            const glm::vec3 direction = (glm::vec3(q) - cameraAsset * q.w) * (q.w < 0.0f ? -1.0f : 1.0f);
            if (direction.z >= -1e-12f)
                continue;
            ++entering;
            const glm::vec3 hit = cameraAsset + direction * (-cameraAsset.z / direction.z);
            const float column = float(hit.x / grid.spacingX + 0.5 * (grid.columns - 1));
            const float row = float(-hit.y / grid.spacingY + 0.5 * (grid.rows - 1));
            c0 = std::min(c0, column);
            c1 = std::max(c1, column);
            r0 = std::min(r0, row);
            r1 = std::max(r1, row);
        }
    }
    if (entering == 0)
        return {}; // no ray of the rectangle enters the scene side of the plane
    if (entering < 4)
        return allViews(grid);
    const auto lowerCell = [](float position, int count) {
        const float clamped = std::clamp(position, 0.0f, float(count - 1));
        return std::min(int(std::floor(clamped)), count - 2);
    };
    const int cMin = lowerCell(c0, grid.columns), cMax = lowerCell(c1, grid.columns) + 1;
    const int rMin = lowerCell(r0, grid.rows), rMax = lowerCell(r1, grid.rows) + 1;
    std::vector<int> views;
    for (int r = rMin; r <= rMax; ++r)
        for (int c = cMin; c <= cMax; ++c)
            views.push_back(r * grid.columns + c);
    return views;
}

glm::mat4 extrapolateView(const glm::mat4& previous, const glm::mat4& current) {
    return current * glm::inverse(previous) * current;
}

std::vector<int> viewsNotIn(const std::vector<int>& next, const std::vector<int>& current) {
    std::vector<int> result;
    std::set_difference(next.begin(), next.end(), current.begin(), current.end(), std::back_inserter(result));
    return result;
}

} // namespace lf::node
