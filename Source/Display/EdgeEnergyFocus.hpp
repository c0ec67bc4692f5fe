#pragma once
// The thesis' autofocus of the zero-parallax plane (Alg. 10, Eq. 4.11): for each focus of a range, the
// energy of a difference of Gaussians of the interleaved (display-native) image. Out-of-focus content turns
// into the lenticular's diagonal pattern, whose DoG energy is high; the in-focus plane has the least. At the
// ends of a wide range the image is so defocused that its energy drops again (thesis Fig. 4.27), so before
// taking the minimum, values are discarded from each end of the range up to the first one above the mean
// (the thesis' text: "removed until they are higher than the average"; Alg. 10's second loop). Those low
// tails lie beyond a shoulder above the mean. When the range is not that wide (a small baseline never
// defocuses that far), an end can be below the mean because it is the rising branch of the dip itself;
// discarding it would cut the dip off, so when the kept minimum sits on the edge of what was kept and the
// curve keeps falling into the discarded part, that part is kept after all (our addition; docs/display.md).
#include "Core/Image.hpp"
#include "Display/GhostWidth.hpp"

#include <functional>
#include <span>
#include <vector>

namespace lf::display {

// DoG parameters; the thesis' were radius 10, σ1 = 0 (the image itself) and σ2 = 10 px.
struct DifferenceOfGaussians {
    int radius = 10;
    float sigma1 = 0.0f;
    float sigma2 = 10.0f;
};

// Mean over the pixels and RGB channels of (G(σ1)·I − G(σ2)·I)², I in [0, 1], Gaussians truncated at
// `radius` and clamped at the borders.
double differenceOfGaussiansEnergy(const ImageRGBA8& image, const DifferenceOfGaussians& dog = {});

// The index range [first, last] of `energies` left after discarding, from each end, the values up to the
// first one above the mean. When that leaves nothing (no value above the mean: a flat curve), all remain.
std::pair<int, int> trimmedBorders(std::span<const double> energies);

// The index of the focus among `energies`: trimmedBorders, the guard above, then the minimum.
int edgeEnergyMinimum(std::span<const double> energies);

// Alg. 10 over the hypotheses: `interleaved(focus)` returns the interleaved image of the quilt refocused to
// that zero-parallax disparity. The choice's costs are the DoG energies.
FocusChoice edgeEnergyFocus(const std::vector<float>& hypotheses,
                            const std::function<ImageRGBA8(float focus)>& interleaved,
                            const DifferenceOfGaussians& dog = {});

} // namespace lf::display
