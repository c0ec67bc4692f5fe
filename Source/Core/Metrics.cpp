#include "Core/Metrics.hpp"

#include <algorithm>

#include "Core/Error.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace lf {

namespace {

void requireSameShape(const char* metric, const ImageF& a, const ImageF& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        fail(Errc::InvalidArgument, metric, " needs images of the same shape, got ", a.width, " x ", a.height,
             " x ", a.channels, " and ", b.width, " x ", b.height, " x ", b.channels);
    }
    if (a.empty()) {
        fail(Errc::InvalidArgument, metric, " needs non-empty images");
    }
}

constexpr int kWindow = 11;
constexpr int kRadius = kWindow / 2;
constexpr double kSigma = 1.5;

std::array<double, kWindow> gaussianWeights() {
    std::array<double, kWindow> weights{};
    double sum = 0.0;
    for (int i = 0; i < kWindow; ++i) {
        const double x = double(i - kRadius);
        weights[std::size_t(i)] = std::exp(-x * x / (2.0 * kSigma * kSigma));
        sum += weights[std::size_t(i)];
    }
    // The 2D window is the outer product, so normalising each 1D factor normalises the window.
    for (double& w : weights) {
        w /= sum;
    }
    return weights;
}

std::vector<double> luma(const ImageF& image) {
    std::vector<double> y(std::size_t(image.width) * std::size_t(image.height));
    for (int row = 0; row < image.height; ++row) {
        for (int x = 0; x < image.width; ++x) {
            const float* p = image.pixel(x, row);
            y[std::size_t(row) * std::size_t(image.width) + std::size_t(x)] =
                image.channels == 1 ? double(p[0]) : 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
        }
    }
    return y;
}

// Gaussian-weighted mean of `plane` for every window that fits inside the image ('valid'), computed
// separably: width - 10 by height - 10 results.
std::vector<double> filterValid(const std::vector<double>& plane, int width, int height) {
    static const auto weights = gaussianWeights();
    const int outWidth = width - 2 * kRadius;
    const int outHeight = height - 2 * kRadius;
    std::vector<double> horizontal(std::size_t(outWidth) * std::size_t(height));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < outWidth; ++x) {
            double sum = 0.0;
            for (int k = 0; k < kWindow; ++k) {
                sum +=
                    weights[std::size_t(k)] * plane[std::size_t(y) * std::size_t(width) + std::size_t(x + k)];
            }
            horizontal[std::size_t(y) * std::size_t(outWidth) + std::size_t(x)] = sum;
        }
    }
    std::vector<double> result(std::size_t(outWidth) * std::size_t(outHeight));
    for (int y = 0; y < outHeight; ++y) {
        for (int x = 0; x < outWidth; ++x) {
            double sum = 0.0;
            for (int k = 0; k < kWindow; ++k) {
                sum += weights[std::size_t(k)] *
                       horizontal[std::size_t(y + k) * std::size_t(outWidth) + std::size_t(x)];
            }
            result[std::size_t(y) * std::size_t(outWidth) + std::size_t(x)] = sum;
        }
    }
    return result;
}

std::size_t requireMask(const char* metric, const ImageF& a, std::span<const std::uint8_t> mask) {
    const std::size_t pixels = std::size_t(a.width) * std::size_t(a.height);
    if (mask.size() != pixels)
        fail(Errc::InvalidArgument, metric, " needs a mask of ", a.width, " x ", a.height, " entries, got ",
             mask.size());
    return pixels;
}

// Calls f(i) with the index of each of the first three channels of every pixel inside the mask; returns how
// many pixels were inside.
template <typename F>
std::size_t forMaskedRgb(std::span<const std::uint8_t> mask, int channels, F f) {
    std::size_t counted = 0;
    for (std::size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i])
            continue;
        ++counted;
        for (std::size_t c = 0; c < 3; ++c)
            f(i * std::size_t(channels) + c);
    }
    return counted;
}

} // namespace

double psnr(const ImageF& a, const ImageF& b) {
    requireSameShape("PSNR", a, b);
    if (a.channels < 3) {
        fail(Errc::InvalidArgument, "PSNR compares RGB and needs at least 3 channels, the images have ",
             a.channels);
    }
    double squaredError = 0.0;
    const std::size_t pixels = std::size_t(a.width) * std::size_t(a.height);
    for (std::size_t i = 0; i < pixels; ++i) {
        for (std::size_t c = 0; c < 3; ++c) {
            const double difference = double(a.data[i * std::size_t(a.channels) + c]) -
                                      double(b.data[i * std::size_t(b.channels) + c]);
            squaredError += difference * difference;
        }
    }
    const double mse = squaredError / double(pixels * 3);
    if (mse == 0.0) {
        return std::numeric_limits<double>::infinity();
    }
    return 10.0 * std::log10(1.0 / mse);
}

double ssim(const ImageF& a, const ImageF& b) {
    requireSameShape("SSIM", a, b);
    if (a.channels == 2) {
        fail(Errc::InvalidArgument, "SSIM needs 1 (luma), 3 or 4 channels, the images have 2");
    }
    if (a.width < kWindow || a.height < kWindow) {
        fail(Errc::InvalidArgument, "SSIM needs images of at least ", kWindow, " x ", kWindow, " px, got ",
             a.width, " x ", a.height);
    }
    const std::vector<double> ya = luma(a);
    const std::vector<double> yb = luma(b);
    std::vector<double> aa(ya.size()), bb(ya.size()), ab(ya.size());
    for (std::size_t i = 0; i < ya.size(); ++i) {
        aa[i] = ya[i] * ya[i];
        bb[i] = yb[i] * yb[i];
        ab[i] = ya[i] * yb[i];
    }
    const auto muA = filterValid(ya, a.width, a.height);
    const auto muB = filterValid(yb, a.width, a.height);
    const auto meanAA = filterValid(aa, a.width, a.height);
    const auto meanBB = filterValid(bb, a.width, a.height);
    const auto meanAB = filterValid(ab, a.width, a.height);
    constexpr double c1 = (0.01 * 1.0) * (0.01 * 1.0);
    constexpr double c2 = (0.03 * 1.0) * (0.03 * 1.0);
    double sum = 0.0;
    for (std::size_t i = 0; i < muA.size(); ++i) {
        const double varianceA = meanAA[i] - muA[i] * muA[i];
        const double varianceB = meanBB[i] - muB[i] * muB[i];
        const double covariance = meanAB[i] - muA[i] * muB[i];
        sum += ((2.0 * muA[i] * muB[i] + c1) * (2.0 * covariance + c2)) /
               ((muA[i] * muA[i] + muB[i] * muB[i] + c1) * (varianceA + varianceB + c2));
    }
    return sum / double(muA.size());
}

double maskedPsnr(const ImageF& a, const ImageF& b, std::span<const std::uint8_t> mask) {
    requireSameShape("PSNR", a, b);
    if (a.channels < 3)
        fail(Errc::InvalidArgument, "PSNR compares RGB and needs at least 3 channels, the images have ",
             a.channels);
    requireMask("masked PSNR", a, mask);
    double squaredError = 0.0;
    const std::size_t counted = forMaskedRgb(mask, a.channels, [&](std::size_t k) {
        const double difference = double(a.data[k]) - double(b.data[k]);
        squaredError += difference * difference;
    });
    if (counted == 0)
        return std::numeric_limits<double>::quiet_NaN();
    const double mse = squaredError / double(counted * 3);
    return mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(1.0 / mse);
}

double maskedSsim(const ImageF& a, const ImageF& b, std::span<const std::uint8_t> mask) {
    requireSameShape("SSIM", a, b);
    if (a.channels == 2)
        fail(Errc::InvalidArgument, "SSIM needs 1 (luma), 3 or 4 channels, the images have 2");
    requireMask("masked SSIM", a, mask);
    static const auto weights = gaussianWeights();
    const std::vector<double> ya = luma(a);
    const std::vector<double> yb = luma(b);
    constexpr double c1 = (0.01 * 1.0) * (0.01 * 1.0);
    constexpr double c2 = (0.03 * 1.0) * (0.03 * 1.0);
    const auto index = [&](int x, int y) {
        return std::size_t(y) * std::size_t(a.width) + std::size_t(x);
    };
    double sum = 0.0;
    std::size_t centres = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!mask[index(x, y)])
                continue;
            double w = 0.0, ma = 0.0, mb = 0.0, aa = 0.0, bb = 0.0, ab = 0.0;
            for (int j = -kRadius; j <= kRadius; ++j)
                for (int i = -kRadius; i <= kRadius; ++i) {
                    const int u = x + i, v = y + j;
                    if (u < 0 || v < 0 || u >= a.width || v >= a.height || !mask[index(u, v)])
                        continue;
                    const double g = weights[std::size_t(i + kRadius)] * weights[std::size_t(j + kRadius)];
                    const double pa = ya[index(u, v)], pb = yb[index(u, v)];
                    w += g;
                    ma += g * pa;
                    mb += g * pb;
                    aa += g * pa * pa;
                    bb += g * pb * pb;
                    ab += g * pa * pb;
                }
            ma /= w;
            mb /= w;
            const double varianceA = std::max(0.0, aa / w - ma * ma);
            const double varianceB = std::max(0.0, bb / w - mb * mb);
            const double covariance = ab / w - ma * mb;
            sum += ((2.0 * ma * mb + c1) * (2.0 * covariance + c2)) /
                   ((ma * ma + mb * mb + c1) * (varianceA + varianceB + c2));
            ++centres;
        }
    return centres ? sum / double(centres) : std::numeric_limits<double>::quiet_NaN();
}

double temporalError(const ImageF& a0, const ImageF& a1, const ImageF& b0, const ImageF& b1,
                     std::span<const std::uint8_t> mask) {
    requireSameShape("temporal error", a0, a1);
    requireSameShape("temporal error", a0, b0);
    requireSameShape("temporal error", a0, b1);
    if (a0.channels < 3)
        fail(Errc::InvalidArgument,
             "the temporal error compares RGB and needs at least 3 channels, the images have ", a0.channels);
    requireMask("temporal error", a0, mask);
    double sum = 0.0;
    const std::size_t counted = forMaskedRgb(mask, a0.channels, [&](std::size_t k) {
        sum +=
            std::abs((double(a1.data[k]) - double(a0.data[k])) - (double(b1.data[k]) - double(b0.data[k])));
    });
    return counted ? sum / double(counted * 3) : std::numeric_limits<double>::quiet_NaN();
}

double median(std::vector<double> values) {
    if (values.empty()) {
        return 0.0;
    }
    std::sort(values.begin(), values.end());
    const std::size_t middle = values.size() / 2;
    return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

} // namespace lf
