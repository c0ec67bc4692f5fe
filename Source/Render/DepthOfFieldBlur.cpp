#include "Render/DepthOfFieldBlur.hpp"

#include "Render/CpuSampling.hpp"
#include "Render/ParallelFor.hpp"

#include <algorithm>
#include <cmath>

namespace lf {

namespace {

// One pass along (ax, ay) with the taps of each pixel given.
ImageF blurPass(const ImageF& colour, const std::vector<int>& taps, int ax, int ay) {
    ImageF out(colour.width, colour.height, colour.channels);
    parallelFor(colour.height, [&](int y) {
        for (int x = 0; x < colour.width; ++x) {
            const int k = taps[std::size_t(y) * colour.width + x];
            const auto at = [&](int step, int c) {
                return colour.at(std::clamp(x + step * ax, 0, colour.width - 1),
                                 std::clamp(y + step * ay, 0, colour.height - 1), c);
            };
            for (int c = 0; c < colour.channels; ++c) {
                if (c == 3) {
                    out.at(x, y, c) = colour.at(x, y, c);
                    continue;
                }
                float sum = float(k + 1) * colour.at(x, y, c);
                for (int i = 0; i < k; ++i) {
                    const float forward = 0.5f * (at(2 * i + 1, c) + at(2 * i + 2, c));
                    const float backward = 0.5f * (at(-2 * i - 1, c) + at(-2 * i - 2, c));
                    sum += float(k - i) * (forward + backward);
                }
                out.at(x, y, c) = sum / float((k + 1) * (k + 1));
            }
        }
    });
    return out;
}

} // namespace

DefocusKernel defocusKernel(const DepthOfField& settings, const FocusRange& range) {
    DefocusKernel kernel;
    kernel.focus = settings.focusDisparity;
    kernel.range = settings.range;
    kernel.maxTaps = settings.maxKernelRadius;
    const float largest = std::max(std::abs(range.min - settings.focusDisparity),
                                   std::abs(range.max - settings.focusDisparity)) -
                          settings.range;
    kernel.tapsPerDefocus = largest > 0.0f ? float(settings.maxKernelRadius) / largest : 0.0f;
    return kernel;
}

int defocusTaps(const DefocusKernel& kernel, float disparity) {
    const float defocus = std::max(0.0f, std::abs(disparity - kernel.focus) - kernel.range);
    return std::min(kernel.maxTaps, int(std::floor(defocus * kernel.tapsPerDefocus + 0.5f)));
}

ImageF applyDepthOfField(const ImageF& colour, const ImageF& focusMap, const DefocusKernel& kernel) {
    std::vector<int> taps(std::size_t(colour.width) * colour.height);
    const float scaleX = float(focusMap.width) / float(colour.width);
    const float scaleY = float(focusMap.height) / float(colour.height);
    for (int y = 0; y < colour.height; ++y) {
        for (int x = 0; x < colour.width; ++x) {
            const float d = sampleMap(focusMap, (float(x) + 0.5f) * scaleX, (float(y) + 0.5f) * scaleY);
            taps[std::size_t(y) * colour.width + x] = defocusTaps(kernel, d);
        }
    }
    return blurPass(blurPass(colour, taps, 1, 0), taps, 0, 1);
}

} // namespace lf
