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

// Separable blur of an RGB float image (3 floats per pixel) with edge clamping. Each pass adds whole shifted
// rows (padded with the edge pixel), so the inner loops are contiguous and vectorise.
std::vector<float> blur(const std::vector<float>& rgb, int width, int height,
                        const std::vector<float>& kernel) {
    const int radius = int(kernel.size() / 2);
    const std::size_t rowFloats = std::size_t(width) * 3;
    std::vector<float> rows(rgb.size()), out(rgb.size());
    parallelFor(height, [&](int y) {
        std::vector<float> padded((std::size_t(width) + 2 * std::size_t(radius)) * 3);
        const float* source = rgb.data() + std::size_t(y) * rowFloats;
        for (int x = -radius; x < width + radius; ++x)
            for (int c = 0; c < 3; ++c)
                padded[std::size_t(x + radius) * 3 + std::size_t(c)] =
                    source[std::size_t(std::clamp(x, 0, width - 1)) * 3 + std::size_t(c)];
        float* target = rows.data() + std::size_t(y) * rowFloats;
        for (int k = 0; k <= 2 * radius; ++k) {
            const float w = kernel[std::size_t(k)];
            const float* shifted = padded.data() + std::size_t(k) * 3;
            for (std::size_t i = 0; i < rowFloats; ++i)
                target[i] += w * shifted[i];
        }
    });
    parallelFor(height, [&](int y) {
        float* target = out.data() + std::size_t(y) * rowFloats;
        for (int k = -radius; k <= radius; ++k) {
            const float w = kernel[std::size_t(k + radius)];
            const float* shifted = rows.data() + std::size_t(std::clamp(y + k, 0, height - 1)) * rowFloats;
            for (std::size_t i = 0; i < rowFloats; ++i)
                target[i] += w * shifted[i];
        }
    });
    return out;
}

} // namespace

double differenceOfGaussiansEnergy(const ImageRGBA8& image, const DifferenceOfGaussians& dog) {
    if (image.empty())
        fail(Errc::InvalidArgument, "the DoG energy of an empty image");
    if (dog.radius < 0 || dog.sigma1 < 0.0f || dog.sigma2 < 0.0f)
        fail(Errc::InvalidArgument, "DoG radius and sigmas must not be negative");
    const std::vector<float> narrow = gaussianKernel(dog.radius, dog.sigma1);
    const std::vector<float> wide = gaussianKernel(dog.radius, dog.sigma2);
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    std::vector<float> rgb(count * 3);
    for (std::size_t i = 0; i < count; ++i)
        for (std::size_t c = 0; c < 3; ++c)
            rgb[i * 3 + c] = float(image.rgba[i * 4 + c]) / 255.0f;
    const std::vector<float> a = dog.sigma1 > 0.0f ? blur(rgb, image.width, image.height, narrow) : rgb;
    const std::vector<float> b = blur(rgb, image.width, image.height, wide);
    double energy = 0.0;
    for (std::size_t i = 0; i < rgb.size(); ++i)
        energy += double(a[i] - b[i]) * double(a[i] - b[i]);
    return energy / double(3 * count);
}

std::pair<int, int> trimmedBorders(std::span<const double> energies) {
    const int n = int(energies.size());
    if (n == 0)
        fail(Errc::InvalidArgument, "no energies to trim");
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

int edgeEnergyMinimum(std::span<const double> energies) {
    auto [first, last] = trimmedBorders(energies);
    const int n = int(energies.size());
    auto minimum = [&] {
        int best = first;
        for (int k = first; k <= last; ++k)
            if (energies[std::size_t(k)] < energies[std::size_t(best)])
                best = k;
        return best;
    };
    int best = minimum();
    // A discarded end into which the curve keeps falling from the kept minimum is the dip's own branch.
    bool restored = false;
    if (best == last && last + 1 < n && energies[std::size_t(last + 1)] < energies[std::size_t(last)]) {
        last = n - 1;
        restored = true;
    }
    if (best == first && first > 0 && energies[std::size_t(first - 1)] < energies[std::size_t(first)]) {
        first = 0;
        restored = true;
    }
    if (restored)
        best = minimum();
    return best;
}

FocusChoice edgeEnergyFocus(const std::vector<float>& hypotheses,
                            const std::function<ImageRGBA8(float focus)>& interleaved,
                            const DifferenceOfGaussians& dog) {
    if (hypotheses.size() < 2)
        fail(Errc::InvalidArgument, "the edge-energy autofocus needs at least 2 hypotheses");
    FocusChoice choice;
    choice.hypotheses = hypotheses;
    for (float focus : hypotheses)
        choice.costs.push_back(differenceOfGaussiansEnergy(interleaved(focus), dog));
    choice.index = edgeEnergyMinimum(choice.costs);
    choice.focus = hypotheses[std::size_t(choice.index)];
    return choice;
}

} // namespace lf::display
