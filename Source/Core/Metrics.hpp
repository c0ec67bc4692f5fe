#pragma once
// Image quality metrics for the evaluation protocol (shared/datasets/README.md): PSNR on RGB and SSIM
// on luma, both computed in double so results are comparable across machines and with references.
#include "Core/Image.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace lf {

// PSNR in dB of the first three channels, values taken as RGB in [0, 1] (peak 1): the MSE is the mean
// over every pixel and the three channels. Identical images give +infinity. Both images need the
// same size and the same channel count (at least 3), else lf::Error.
double psnr(const ImageF& a, const ImageF& b);

// Mean SSIM (Wang et al. 2004) on luma Y = 0.299 R + 0.587 G + 0.114 B (a 1-channel image is taken as
// luma itself), with an 11 x 11 normalised Gaussian window, σ = 1.5, K1 = 0.01, K2 = 0.03, L = 1,
// averaged over the 'valid' region (window centres at least 5 px from every border). Needs the same
// size and channel count (1, 3 or 4) and at least 11 x 11 px, else lf::Error.
double ssim(const ImageF& a, const ImageF& b);

// The same over part of the image, for frames of which only some pixels are meant to match (the pixels a
// light field covers in a scene, DESIGN §3 "Measured in place"). `mask` holds width x height entries, row
// major, non-zero for a pixel inside; an empty mask gives NaN, and a mask of the wrong size lf::Error.
// PSNR: the MSE over the mask's pixels and the three channels.
double maskedPsnr(const ImageF& a, const ImageF& b, std::span<const std::uint8_t> mask);
// SSIM as above, averaged over the window centres inside the mask; each window's means, variances and
// covariance are taken over its pixels inside the mask (the Gaussian weights renormalised over them), so no
// pixel outside the mask enters. No 'valid' border: windows are cut by the image edges like by the mask.
double maskedSsim(const ImageF& a, const ImageF& b, std::span<const std::uint8_t> mask);
// Temporal error between consecutive frames (issue 12): the mean over the mask's pixels and the RGB channels
// of
// |(a1 - a0) - (b1 - b0)|, where a0, a1 are rendered and b0, b1 the true frames t-1, t (values in [0, 1]).
double temporalError(const ImageF& a0, const ImageF& a1, const ImageF& b0, const ImageF& b1,
                     std::span<const std::uint8_t> mask);

// Median of the values (mean of the two middle ones for an even count); 0 for none. Used for timings.
double median(std::vector<double> values);

} // namespace lf
