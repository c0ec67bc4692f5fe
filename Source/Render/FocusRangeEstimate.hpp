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

// How the block minima become a range (measured on Lego Knights, which has no range of its own:
// docs/benchmarks.md, issue 13).
struct RangeEstimateParameters {
    float trim = 0.02f;   // the fraction of the blocks dropped at each end, as outliers
    float margin = 0.15f; // the range is widened by this fraction of its span at each end
};

// Per-block minima between the wide scan's steps (the vertex of the parabola through the minimum and its
// neighbours), blocks whose minimum is an end of the scan left out (they found none inside it); the lowest
// and highest `trim` of them dropped as outliers, then min..max of the rest, widened by `margin` of its
// span at each end (a block's minimum is its content's typical disparity, not its extreme: a ground plane
// reaches nearer at the image's edge than its last block's minimum), within the wide scan; when every block
// has the same minimum, the wide scan's steps on either side of it. The thesis' standard-score trimming (|z|
// > 2) kept a far tail of aliased minima on periodic texture and cut the near ground (Lego Knights stride 8:
// -1.91..0.98 px against -1.49..1.17).
FocusRange rangeFromBlockCosts(std::span<const float> blockCosts, std::span<const float> disparities,
                               const RangeEstimateParameters& parameters = {});

// The hypothesis whose dispersion summed over all blocks is lowest.
float globalFocusFromBlockCosts(std::span<const float> blockCosts, std::span<const float> disparities);

} // namespace lf
