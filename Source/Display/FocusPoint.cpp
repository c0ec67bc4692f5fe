#include "Display/FocusPoint.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace lf::display {

std::optional<FocusPoint> depthOfFieldFocusPoint(const ImageF& focusMap, float zeroParallax,
                                                 float tolerance) {
    const int width = focusMap.width;
    const int height = focusMap.height;
    std::vector<unsigned char> mask(std::size_t(width) * std::size_t(height), 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float d = focusMap.at(x, y);
            mask[std::size_t(y) * width + x] = std::isfinite(d) && std::abs(d - zeroParallax) < tolerance;
        }
    // 3 x 3 median of a binary mask: a texel stays set when at least 5 of its (clamped) neighbourhood are.
    std::vector<unsigned char> filtered(mask.size(), 0);
    double sumX = 0.0, sumY = 0.0;
    long count = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            int set = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int sx = std::min(std::max(x + dx, 0), width - 1);
                    const int sy = std::min(std::max(y + dy, 0), height - 1);
                    set += mask[std::size_t(sy) * width + sx];
                }
            if (set >= 5) {
                filtered[std::size_t(y) * width + x] = 1;
                sumX += x;
                sumY += y;
                ++count;
            }
        }
    if (count == 0)
        return std::nullopt;
    const double meanX = sumX / double(count);
    const double meanY = sumY / double(count);
    FocusPoint best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            if (filtered[std::size_t(y) * width + x]) {
                const double distance = (x - meanX) * (x - meanX) + (y - meanY) * (y - meanY);
                if (distance < bestDistance) {
                    bestDistance = distance;
                    best = {x, y, focusMap.at(x, y)};
                }
            }
    return best;
}

} // namespace lf::display
