#pragma once
// Host-side parts of the automatic focus range (thesis Alg. 4) and of the best single focus, shared
// by the CPU reference and the GPU renderer. Both backends produce the same "block costs": for each
// 16 x 16 block of the image and each hypothesis, the mean single-tap dispersion over the block.
#include "Core/Grid.hpp"

#include <span>
#include <vector>

namespace lf {

inline constexpr int kRangeBlockSize = 16;
inline constexpr int kWideScanCount = 65;

// The wide scan of Alg. 4 / Eq. 3.2-3.4: f = D·t³ for t evenly spaced in [−1, 1], so hypotheses are
// dense around zero disparity. D is an eighth of the view's larger side.
std::vector<float> wideScanDisparities(int width, int height, int count = kWideScanCount);

// The four views of the grid's central cell and the novel position at that cell's centre.
struct CentralCell {
    float column = 0.0f;
    float row = 0.0f;
};
CentralCell centralCell(const GridMetadata& grid);

// Per-block minima, outliers removed by standard score (|z| > zLimit), then min..max of the rest,
// widened by one wide-scan step at each end so the true extreme is inside the range.
FocusRange rangeFromBlockCosts(std::span<const float> blockCosts, std::span<const float> disparities,
                               float zLimit = 2.0f);

// The hypothesis whose dispersion summed over all blocks is lowest.
float globalFocusFromBlockCosts(std::span<const float> blockCosts, std::span<const float> disparities);

} // namespace lf
