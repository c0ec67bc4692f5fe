#include "Core/Error.hpp"
#include "Core/Metrics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

constexpr double kC1 = 0.01 * 0.01;
constexpr double kC2 = 0.03 * 0.03;

// Values k/256 and offsets 1/16 are exact in float, so the MSE is exactly δ².
ImageF steppedImage(int width, int height, int channels) {
    ImageF image(width, height, channels);
    for (std::size_t i = 0; i < image.data.size(); ++i) {
        image.data[i] = float((i * 7) % 200) / 256.0f;
    }
    return image;
}

ImageF constantImage(int width, int height, int channels, float value) {
    return ImageF(width, height, channels, value);
}

// A grey checkerboard, mean ± amplitude, the + cells where x + y is even.
ImageF checkerboard(int size, float mean, float amplitude, int channels) {
    ImageF image(size, size, channels);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            for (int c = 0; c < channels; ++c) {
                image.at(x, y, c) = (x + y) % 2 == 0 ? mean + amplitude : mean - amplitude;
            }
        }
    }
    return image;
}

} // namespace

TEST_CASE("Metrics: PSNR of a constant offset is 10·log10(1/δ²)", "[core][metrics]") {
    const ImageF a = steppedImage(16, 9, 3);
    ImageF b = a;
    const float delta = 1.0f / 16.0f;
    for (float& v : b.data) {
        v += delta;
    }
    CHECK(psnr(a, b) == Approx(10.0 * std::log10(1.0 / (double(delta) * double(delta)))).epsilon(1e-12));
    CHECK(psnr(a, b) == Approx(24.0823996531).epsilon(1e-10));
}

TEST_CASE("Metrics: PSNR uses RGB only and is infinite for identical images", "[core][metrics]") {
    const ImageF a = steppedImage(8, 8, 4);
    ImageF b = a;
    CHECK(psnr(a, b) == std::numeric_limits<double>::infinity());
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            b.at(x, y, 3) = 0.0f; // alpha differs: ignored
        }
    }
    CHECK(psnr(a, b) == std::numeric_limits<double>::infinity());
    // One channel of one pixel off by 0.5: MSE = 0.25 / (64 · 3).
    b.at(3, 4, 1) += 0.5f;
    CHECK(psnr(a, b) == Approx(10.0 * std::log10(64.0 * 3.0 / 0.25)).epsilon(1e-9));
}

TEST_CASE("Metrics: shape mismatches are errors", "[core][metrics]") {
    CHECK_THROWS_WITH(psnr(ImageF(4, 4, 3), ImageF(4, 5, 3)),
                      Contains("same shape") && Contains("4 x 5 x 3"));
    CHECK_THROWS_WITH(psnr(ImageF(4, 4, 3), ImageF(4, 4, 4)), Contains("same shape"));
    CHECK_THROWS_WITH(psnr(ImageF(4, 4, 1), ImageF(4, 4, 1)), Contains("at least 3 channels"));
    CHECK_THROWS_WITH(ssim(ImageF(16, 16, 3), ImageF(16, 12, 3)), Contains("same shape"));
    CHECK_THROWS_WITH(ssim(ImageF(10, 16, 3), ImageF(10, 16, 3)), Contains("at least 11 x 11"));
}

TEST_CASE("Metrics: SSIM of identical images is 1", "[core][metrics]") {
    const ImageF a = steppedImage(23, 17, 3);
    CHECK(ssim(a, a) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("Metrics: SSIM of constant images is (2μaμb + C1)/(μa² + μb² + C1)", "[core][metrics]") {
    const double ma = 0.25, mb = 0.625; // exact in float
    const double expected = (2 * ma * mb + kC1) / (ma * ma + mb * mb + kC1);
    CHECK(ssim(constantImage(20, 15, 1, float(ma)), constantImage(20, 15, 1, float(mb))) ==
          Approx(expected).epsilon(1e-12));
    CHECK(ssim(constantImage(20, 15, 3, float(ma)), constantImage(20, 15, 3, float(mb))) ==
          Approx(expected).epsilon(1e-9));
    // Luma weights: pure red vs pure green are Y = 0.299 and Y = 0.587.
    ImageF red(12, 12, 3), green(12, 12, 3);
    for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 12; ++x) {
            red.at(x, y, 0) = 1.0f;
            green.at(x, y, 1) = 1.0f;
        }
    }
    const double yr = 0.299, yg = 0.587;
    CHECK(ssim(red, green) == Approx((2 * yr * yg + kC1) / (yr * yr + yg * yg + kC1)).epsilon(1e-9));
}

TEST_CASE("Metrics: SSIM of two in-phase checkerboards matches the closed form", "[core][metrics]") {
    // With the normalised 1D Gaussian g (σ = 1.5, 11 taps) and s = Σ (−1)^i g_i, a window centred on a
    // + cell weighs the + cells by (1 + s²)/2, so its mean is m + h·s², its variance h²(1 − s⁴), and
    // the covariance of the two boards is ha·hb·(1 − s⁴). Windows on − cells have mean m − h·s².
    double sum = 0.0, alternating = 0.0;
    for (int i = -5; i <= 5; ++i) {
        const double g = std::exp(-double(i * i) / (2.0 * 1.5 * 1.5));
        sum += g;
        alternating += (i % 2 == 0 ? g : -g);
    }
    const double s2 = (alternating / sum) * (alternating / sum);
    const double ma = 0.5, ha = 0.25, mb = 0.375, hb = 0.125;
    auto windowSsim = [&](double sign) {
        const double muA = ma + sign * ha * s2, muB = mb + sign * hb * s2;
        const double varA = ha * ha * (1 - s2 * s2), varB = hb * hb * (1 - s2 * s2),
                     cov = ha * hb * (1 - s2 * s2);
        return ((2 * muA * muB + kC1) * (2 * cov + kC2)) /
               ((muA * muA + muB * muB + kC1) * (varA + varB + kC2));
    };
    // 32 x 32 gives a 22 x 22 valid region: as many windows on + cells as on − cells.
    const double expected = (windowSsim(+1) + windowSsim(-1)) / 2;
    CHECK(ssim(checkerboard(32, float(ma), float(ha), 1), checkerboard(32, float(mb), float(hb), 1)) ==
          Approx(expected).epsilon(1e-10));
    CHECK(ssim(checkerboard(32, float(ma), float(ha), 3), checkerboard(32, float(mb), float(hb), 3)) ==
          Approx(expected).epsilon(1e-8));
    CHECK(expected < 0.99); // the case is not trivially 1
}

TEST_CASE("Metrics: masked PSNR counts the mask's pixels only", "[core][metrics][masked]") {
    ImageF a = steppedImage(16, 12, 4);
    ImageF b = a;
    std::vector<std::uint8_t> mask(16 * 12, 0);
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 8; ++x) {
            mask[std::size_t(y * 16 + x)] = 1;
            for (int c = 0; c < 3; ++c)
                b.at(x, y, c) += 1.0f / 16.0f; // inside: off by 1/16
        }
    for (int y = 0; y < 12; ++y)
        for (int x = 8; x < 16; ++x)
            b.at(x, y, 0) = 1.0f; // outside: far off, and never counted
    CHECK(maskedPsnr(a, b, mask) == Approx(10.0 * std::log10(256.0)).epsilon(1e-9));
    // A full mask is the whole-frame PSNR; an empty one has nothing to score.
    const std::vector<std::uint8_t> all(16 * 12, 1), none(16 * 12, 0);
    CHECK(maskedPsnr(a, b, all) == Approx(psnr(a, b)).epsilon(1e-12));
    CHECK(std::isnan(maskedPsnr(a, b, none)));
    CHECK(std::isinf(maskedPsnr(a, a, all)));
    CHECK_THROWS_WITH(maskedPsnr(a, b, std::vector<std::uint8_t>(10, 1)), Contains("mask of 16 x 12"));
}

TEST_CASE("Metrics: masked SSIM never looks outside its mask", "[core][metrics][masked]") {
    // Two identical checkerboards inside the mask, anything at all outside it: SSIM 1.
    ImageF a = checkerboard(24, 0.5f, 0.2f, 3);
    ImageF b = a;
    std::vector<std::uint8_t> mask(24 * 24, 0);
    for (int y = 4; y < 20; ++y)
        for (int x = 6; x < 18; ++x)
            mask[std::size_t(y * 24 + x)] = 1;
    for (int y = 0; y < 24; ++y)
        for (int x = 0; x < 24; ++x)
            if (!mask[std::size_t(y * 24 + x)])
                b.at(x, y, 0) = b.at(x, y, 1) = b.at(x, y, 2) = float((x * 13 + y * 7) % 10) / 10.0f;
    CHECK(maskedSsim(a, b, mask) == Approx(1.0).epsilon(1e-12));
    // Constant images inside the mask: each window is the closed form of the unmasked SSIM.
    const ImageF grey = constantImage(24, 24, 1, 0.4f), light = constantImage(24, 24, 1, 0.6f);
    CHECK(maskedSsim(grey, light, mask) == Approx((2 * 0.4 * 0.6 + kC1) / (0.16 + 0.36 + kC1)).epsilon(1e-6));
    // Boards of different contrast score below 1.
    const ImageF c = checkerboard(24, 0.5f, 0.1f, 3);
    CHECK(maskedSsim(a, c, mask) < 0.999);
    CHECK(std::isnan(maskedSsim(a, b, std::vector<std::uint8_t>(24 * 24, 0))));
}

TEST_CASE("Metrics: the temporal error compares frame-to-frame changes", "[core][metrics][masked]") {
    // The rendered frames brighten by 0.25 from t-1 to t, the truth by 0.125: |0.25 - 0.125| = 0.125 on
    // every channel of every masked pixel; a rendering that is off by a constant has no temporal error.
    const ImageF a0 = constantImage(8, 8, 4, 0.25f), a1 = constantImage(8, 8, 4, 0.5f);
    const ImageF b0 = constantImage(8, 8, 4, 0.125f), b1 = constantImage(8, 8, 4, 0.25f);
    std::vector<std::uint8_t> mask(64, 1);
    CHECK(temporalError(a0, a1, b0, b1, mask) == Approx(0.125));
    CHECK(temporalError(b0, b1, b0, b1, mask) == 0.0);
    const ImageF offset0 = constantImage(8, 8, 4, 0.375f), offset1 = constantImage(8, 8, 4, 0.5f);
    CHECK(temporalError(offset0, offset1, b0, b1, mask) == 0.0);
    // One channel of one pixel changes: it counts for a third of that pixel over the pixels in the mask.
    ImageF c1 = b1;
    c1.at(2, 3, 1) += 0.75f;
    std::fill(mask.begin(), mask.end(), 0);
    mask[3 * 8 + 2] = mask[0] = 1;
    CHECK(temporalError(b0, c1, b0, b1, mask) == Approx(0.75 / 6.0));
    CHECK(std::isnan(temporalError(b0, c1, b0, b1, std::vector<std::uint8_t>(64, 0))));
    CHECK_THROWS_WITH(temporalError(a0, constantImage(4, 4, 4, 0.0f), b0, b1, mask), Contains("same shape"));
}
