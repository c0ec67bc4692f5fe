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

double median(std::vector<double> values) {
    if (values.empty()) {
        return 0.0;
    }
    std::sort(values.begin(), values.end());
    const std::size_t middle = values.size() / 2;
    return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

} // namespace lf
