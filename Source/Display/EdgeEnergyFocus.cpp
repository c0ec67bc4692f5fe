#include "Display/EdgeEnergyFocus.hpp"

#include "Core/Error.hpp"
#include "Render/ParallelFor.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lf::display {
namespace {

std::vector<float> gaussianKernel(int radius, float sigma) {
    std::vector<float> kernel(std::size_t(2 * radius + 1), 0.0f);
    if (sigma <= 0.0f) {
        kernel[std::size_t(radius)] = 1.0f; // σ = 0: the identity
        return kernel;
    }
    double sum = 0.0;
    for (int i = -radius; i <= radius; ++i)
        sum += kernel[std::size_t(i + radius)] = float(std::exp(-double(i * i) / (2.0 * sigma * sigma)));
    for (float& w : kernel)
        w = float(w / sum);
    return kernel;
}

// Separable blur of one channel plane (width x height) with edge clamping.
std::vector<float> blur(const std::vector<float>& plane, int width, int height,
                        const std::vector<float>& kernel) {
    const int radius = int(kernel.size() / 2);
    std::vector<float> rows(plane.size()), out(plane.size());
    parallelFor(height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            float sum = 0.0f;
            for (int i = -radius; i <= radius; ++i)
                sum += kernel[std::size_t(i + radius)] *
                       plane[std::size_t(y) * width + std::clamp(x + i, 0, width - 1)];
            rows[std::size_t(y) * width + x] = sum;
        }
    });
    parallelFor(height, [&](int y) {
        for (int x = 0; x < width; ++x) {
            float sum = 0.0f;
            for (int i = -radius; i <= radius; ++i)
                sum += kernel[std::size_t(i + radius)] *
                       rows[std::size_t(std::clamp(y + i, 0, height - 1)) * width + x];
            out[std::size_t(y) * width + x] = sum;
        }
    });
    return out;
}

} // namespace

double differenceOfGaussiansEnergy(const ImageRGBA8& image, const DifferenceOfGaussians& dog) {
    if (image.empty())
        fail("the DoG energy of an empty image");
    if (dog.radius < 0 || dog.sigma1 < 0.0f || dog.sigma2 < 0.0f)
        fail("DoG radius and sigmas must not be negative");
    const std::vector<float> narrow = gaussianKernel(dog.radius, dog.sigma1);
    const std::vector<float> wide = gaussianKernel(dog.radius, dog.sigma2);
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    double energy = 0.0;
    for (int c = 0; c < 3; ++c) {
        std::vector<float> plane(count);
        for (std::size_t i = 0; i < count; ++i)
            plane[i] = float(image.rgba[i * 4 + std::size_t(c)]) / 255.0f;
        const std::vector<float> a =
            dog.sigma1 > 0.0f ? blur(plane, image.width, image.height, narrow) : plane;
        const std::vector<float> b = blur(plane, image.width, image.height, wide);
        for (std::size_t i = 0; i < count; ++i)
            energy += double(a[i] - b[i]) * double(a[i] - b[i]);
    }
    return energy / double(3 * count);
}

std::pair<int, int> trimmedBorders(std::span<const double> energies) {
    const int n = int(energies.size());
    if (n == 0)
        fail("no energies to trim");
    const double mean = std::accumulate(energies.begin(), energies.end(), 0.0) / n;
    int first = 0;
    while (first < n && !(energies[std::size_t(first)] > mean))
        ++first;
    int last = n - 1;
    while (last >= 0 && !(energies[std::size_t(last)] > mean))
        --last;
    if (first > last)
        return {0, n - 1};
    return {first, last};
}

FocusChoice edgeEnergyFocus(const std::vector<float>& hypotheses,
                            const std::function<ImageRGBA8(float focus)>& interleaved,
                            const DifferenceOfGaussians& dog) {
    if (hypotheses.size() < 2)
        fail("the edge-energy autofocus needs at least 2 hypotheses");
    FocusChoice choice;
    choice.hypotheses = hypotheses;
    for (float focus : hypotheses)
        choice.costs.push_back(differenceOfGaussiansEnergy(interleaved(focus), dog));
    const auto [first, last] = trimmedBorders(choice.costs);
    choice.index = first;
    for (int k = first; k <= last; ++k)
        if (choice.costs[std::size_t(k)] < choice.costs[std::size_t(choice.index)])
            choice.index = k;
    choice.focus = hypotheses[std::size_t(choice.index)];
    return choice;
}

} // namespace lf::display
