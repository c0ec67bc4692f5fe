#include "Render/MapFilters.hpp"

#include "Core/Error.hpp"
#include "Render/ParallelFor.hpp"
#include "lf_shared.h"

#include "colour_distance.h"
#include "weighted_median.h"

#include <glm/gtc/packing.hpp>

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

ImageF weightedMedianFilter(const ImageF& map, const ImageF& guide, float sigma) {
    if (guide.width != map.width || guide.height != map.height || guide.channels < 3) {
        fail(Errc::InvalidArgument, "the weighted median's guide is ", guide.width, " x ", guide.height,
             " x ", guide.channels, ", the map ", map.width, " x ", map.height,
             " (it needs the scan's colours at the map's size)");
    }
    auto colourAt = [&](int x, int y) {
        const float* p = guide.pixel(std::clamp(x, 0, guide.width - 1), std::clamp(y, 0, guide.height - 1));
        return glm::vec3(p[0], p[1], p[2]);
    };
    return filterEachTexel(map, [&](int x, int y) {
        float values[LF_WEIGHTED_MEDIAN_TAPS];
        float weights[LF_WEIGHTED_MEDIAN_TAPS];
        const glm::vec3 centre = colourAt(x, y);
        int n = 0;
        for (int dy = -LF_WEIGHTED_MEDIAN_RADIUS; dy <= LF_WEIGHTED_MEDIAN_RADIUS; ++dy) {
            for (int dx = -LF_WEIGHTED_MEDIAN_RADIUS; dx <= LF_WEIGHTED_MEDIAN_RADIUS; ++dx) {
                values[n] = clampedAt(map, x + dx, y + dy);
                weights[n] = shader::guideWeight(centre, colourAt(x + dx, y + dy), sigma);
                ++n;
            }
        }
        return shader::weightedMedian(values, weights, n);
    });
}

ImageF halfPrecision(ImageF image) {
    for (float& v : image.data) {
        v = glm::unpackHalf1x16(glm::packHalf1x16(v));
    }
    return image;
}

ImageF applyMapFilter(const ImageF& map, MapFilter filter, const MapGuide& guide) {
    switch (filter) {
    case MapFilter::Median:
        return medianFilter3x3(map);
    case MapFilter::Kuwahara:
        return kuwaharaFilter(map);
    case MapFilter::SymmetricNearestNeighbour:
        return symmetricNearestNeighbourFilter(map);
    case MapFilter::WeightedMedian:
        if (!guide.colours) {
            fail(Errc::InvalidArgument, "the weighted median filter needs the scan's guide colours");
        }
        return weightedMedianFilter(map, *guide.colours, guide.sigma);
    }
    return map;
}

ImageF applyMapFilters(ImageF map, std::span<const MapFilter> filters, const MapGuide& guide) {
    for (const MapFilter filter : filters) {
        map = applyMapFilter(map, filter, guide);
    }
    return map;
}

} // namespace lf
