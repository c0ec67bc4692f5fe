#include "Render/MapFilters.hpp"

#include "Render/ParallelFor.hpp"

#include <algorithm>
#include <array>

namespace lf {

namespace {

float clampedAt(const ImageF& map, int x, int y) {
    return map.at(std::clamp(x, 0, map.width - 1), std::clamp(y, 0, map.height - 1));
}

// Runs `texel(x, y)` for every texel of a map of the same size as `map`.
template <class PerTexel>
ImageF filterEachTexel(const ImageF& map, PerTexel texel) {
    ImageF out(map.width, map.height, 1);
    parallelFor(map.height, [&](int y) {
        for (int x = 0; x < map.width; ++x) {
            out.at(x, y) = texel(x, y);
        }
    });
    return out;
}

} // namespace

ImageF medianFilter3x3(const ImageF& map) {
    return filterEachTexel(map, [&](int x, int y) {
        std::array<float, 9> window{};
        int i = 0;
        for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
                window[std::size_t(i++)] = clampedAt(map, x + dx, y + dy);
            }
        }
        std::nth_element(window.begin(), window.begin() + 4, window.end());
        return window[4];
    });
}

ImageF kuwaharaFilter(const ImageF& map) {
    // Quadrant origins relative to the texel, in the order ties are broken (same as kuwahara.comp).
    constexpr std::array<std::array<int, 2>, 4> origins{{{-2, -2}, {0, -2}, {-2, 0}, {0, 0}}};
    return filterEachTexel(map, [&](int x, int y) {
        float bestMean = 0.0f;
        float bestVariance = 0.0f;
        for (std::size_t q = 0; q < origins.size(); ++q) {
            float sum = 0.0f;
            for (int dy = 0; dy < 3; ++dy) {
                for (int dx = 0; dx < 3; ++dx) {
                    sum += clampedAt(map, x + origins[q][0] + dx, y + origins[q][1] + dy);
                }
            }
            const float mean = sum / 9.0f;
            float squares = 0.0f;
            for (int dy = 0; dy < 3; ++dy) {
                for (int dx = 0; dx < 3; ++dx) {
                    const float d = clampedAt(map, x + origins[q][0] + dx, y + origins[q][1] + dy) - mean;
                    squares += d * d;
                }
            }
            if (q == 0 || squares < bestVariance) {
                bestMean = mean;
                bestVariance = squares;
            }
        }
        return bestMean;
    });
}

ImageF symmetricNearestNeighbourFilter(const ImageF& map) {
    // One texel of each opposite pair; the other is its negation (same order as snn.comp).
    constexpr std::array<std::array<int, 2>, 4> pairs{{{-1, -1}, {0, -1}, {1, -1}, {-1, 0}}};
    return filterEachTexel(map, [&](int x, int y) {
        const float centre = map.at(x, y);
        float sum = 0.0f;
        for (const auto& [dx, dy] : pairs) {
            const float a = clampedAt(map, x + dx, y + dy);
            const float b = clampedAt(map, x - dx, y - dy);
            sum += std::abs(a - centre) <= std::abs(b - centre) ? a : b;
        }
        return sum * 0.25f;
    });
}

ImageF applyMapFilter(const ImageF& map, MapFilter filter) {
    switch (filter) {
    case MapFilter::Median:
        return medianFilter3x3(map);
    case MapFilter::Kuwahara:
        return kuwaharaFilter(map);
    case MapFilter::SymmetricNearestNeighbour:
        return symmetricNearestNeighbourFilter(map);
    }
    return map;
}

ImageF applyMapFilters(ImageF map, std::span<const MapFilter> filters) {
    for (const MapFilter filter : filters) {
        map = applyMapFilter(map, filter);
    }
    return map;
}

} // namespace lf
