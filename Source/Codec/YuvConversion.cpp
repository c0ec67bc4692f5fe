#include "Codec/YuvConversion.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace lf::codec {

namespace {

struct LumaWeights {
    double kr = 0.0;
    double kb = 0.0;
    double kg() const { return 1.0 - kr - kb; }
};

LumaWeights lumaWeights(YuvMatrix matrix) {
    if (matrix == YuvMatrix::Bt601) {
        return {0.299, 0.114};
    }
    return {0.2126, 0.0722};
}

// Code-value scales: Y = yOffset + yRange * Y' and C = cOffset + cRange * C with Y' in [0, 1], C in
// [-0.5, 0.5] (ITU-R BT.601/709 limited range scaled by 2^(n-8), or full range).
struct CodeScales {
    double yOffset, yRange, cOffset, cRange;
};

CodeScales codeScales(YuvRange range, int bitDepth) {
    const double step = double(1 << (bitDepth - 8));
    if (range == YuvRange::Limited) {
        return {16.0 * step, 219.0 * step, 128.0 * step, 224.0 * step};
    }
    const double maxCode = double((1 << bitDepth) - 1);
    return {0.0, maxCode, double(1 << (bitDepth - 1)), maxCode};
}

constexpr int kFixedBits = 16;

// One row of the integer RGB -> code value transform: value = (r*R + g*G + b*B + offset) >> 16.
struct FixedRow {
    int64_t r, g, b, offset;
    // Code value of the mean of `count` pixels whose channels sum to (sumR, sumG, sumB), rounded.
    int apply(int64_t sumR, int64_t sumG, int64_t sumB, int64_t count, int maxCode) const {
        const int64_t total = r * sumR + g * sumG + b * sumB + offset * count;
        const int64_t denominator = count << kFixedBits;
        const int64_t value = total >= 0 ? (total + denominator / 2) / denominator
                                         : -((-total + denominator / 2) / denominator);
        return int(std::clamp<int64_t>(value, 0, maxCode));
    }
};

int64_t fixed(double value) {
    return int64_t(std::llround(value * double(1 << kFixedBits)));
}

struct FixedTransform {
    FixedRow y, cb, cr;
};

FixedTransform fixedTransform(const YuvFormat& format) {
    const LumaWeights w = lumaWeights(format.matrix);
    const CodeScales s = codeScales(format.range, format.bitDepth);
    const double a = s.yRange / 255.0;
    const double cbScale = s.cRange / 255.0 / (2.0 * (1.0 - w.kb));
    const double crScale = s.cRange / 255.0 / (2.0 * (1.0 - w.kr));
    FixedTransform t;
    t.y = {fixed(a * w.kr), fixed(a * w.kg()), fixed(a * w.kb), fixed(s.yOffset)};
    t.cb = {fixed(-cbScale * w.kr), fixed(-cbScale * w.kg()), fixed(cbScale * (1.0 - w.kb)),
            fixed(s.cOffset)};
    t.cr = {fixed(crScale * (1.0 - w.kr)), fixed(-crScale * w.kg()), fixed(-crScale * w.kb),
            fixed(s.cOffset)};
    return t;
}

void allocatePlanes(YuvFrame& frame) {
    for (int plane = 0; plane < 3; ++plane) {
        const size_t samples = size_t(frame.planeWidth(plane)) * size_t(frame.planeHeight(plane));
        if (frame.bitDepth > 8) {
            frame.planes16[plane].assign(samples, 0);
        } else {
            frame.planes8[plane].assign(samples, 0);
        }
    }
}

void store(YuvFrame& frame, int plane, size_t index, int value) {
    if (frame.bitDepth > 8) {
        frame.planes16[plane][index] = uint16_t(value);
    } else {
        frame.planes8[plane][index] = uint8_t(value);
    }
}

int sample(const YuvFrame& frame, int plane, int x, int y) {
    const size_t index = size_t(y) * size_t(frame.planeWidth(plane)) + size_t(x);
    return frame.bitDepth > 8 ? int(frame.planes16[plane][index]) : int(frame.planes8[plane][index]);
}

// Chroma at luma pixel (x, y) times 16: bilinear between the centre-sited samples of a 4:2:0 plane, or
// the sample itself (times 16) for 4:4:4. Integer, so the shader computes exactly the same value.
int chromaTimes16(const YuvFrame& frame, int plane, int x, int y) {
    if (frame.chroma == ChromaFormat::Yuv444) {
        return 16 * sample(frame, plane, x, y);
    }
    const int cw = frame.planeWidth(plane);
    const int ch = frame.planeHeight(plane);
    // Luma x = 2i maps to chroma i - 1/4 (neighbour i - 1), x = 2i + 1 to i + 1/4 (neighbour i + 1).
    const int cx = x / 2;
    const int cy = y / 2;
    const int nx = std::clamp(cx + ((x & 1) ? 1 : -1), 0, cw - 1);
    const int ny = std::clamp(cy + ((y & 1) ? 1 : -1), 0, ch - 1);
    return 9 * sample(frame, plane, cx, cy) + 3 * sample(frame, plane, nx, cy) +
           3 * sample(frame, plane, cx, ny) + sample(frame, plane, nx, ny);
}

uint8_t toByte(float value) {
    const float clamped = std::clamp(value, 0.0f, 1.0f);
    return uint8_t(std::lround(clamped * 255.0f));
}

} // namespace

YuvFrame rgbToYuv(const ImageRGBA8& image, const YuvFormat& format) {
    if (image.empty()) {
        fail(Errc::InvalidArgument, "cannot convert an empty image to YUV");
    }
    if (format.bitDepth != 8 && format.bitDepth != 10) {
        fail(Errc::InvalidArgument, "YUV bit depth ", format.bitDepth, " is not supported (8 or 10)");
    }
    YuvFrame frame;
    frame.width = image.width;
    frame.height = image.height;
    frame.chroma = format.chroma;
    frame.bitDepth = format.bitDepth;
    allocatePlanes(frame);
    const FixedTransform t = fixedTransform(format);
    const int maxCode = (1 << format.bitDepth) - 1;

    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const uint8_t* p = image.pixel(x, y);
            store(frame, 0, size_t(y) * size_t(image.width) + size_t(x),
                  t.y.apply(p[0], p[1], p[2], 1, maxCode));
        }
    }
    const int factor = format.chroma == ChromaFormat::Yuv420 ? 2 : 1;
    const int cw = frame.planeWidth(1);
    const int chh = frame.planeHeight(1);
    for (int cy = 0; cy < chh; ++cy) {
        for (int cx = 0; cx < cw; ++cx) {
            int64_t sum[3] = {0, 0, 0};
            int64_t count = 0;
            for (int y = cy * factor; y < std::min(image.height, (cy + 1) * factor); ++y) {
                for (int x = cx * factor; x < std::min(image.width, (cx + 1) * factor); ++x) {
                    const uint8_t* p = image.pixel(x, y);
                    sum[0] += p[0];
                    sum[1] += p[1];
                    sum[2] += p[2];
                    ++count;
                }
            }
            const size_t index = size_t(cy) * size_t(cw) + size_t(cx);
            store(frame, 1, index, t.cb.apply(sum[0], sum[1], sum[2], count, maxCode));
            store(frame, 2, index, t.cr.apply(sum[0], sum[1], sum[2], count, maxCode));
        }
    }
    return frame;
}

YuvToRgbTransform yuvToRgbTransform(YuvMatrix matrix, YuvRange range, int bitDepth) {
    const LumaWeights w = lumaWeights(matrix);
    const CodeScales s = codeScales(range, bitDepth);
    YuvToRgbTransform t;
    t.yOffset = float(s.yOffset);
    t.yScale = float(1.0 / s.yRange);
    t.cOffset = float(s.cOffset);
    t.cScale = float(1.0 / s.cRange);
    // R = Y' + 2(1 - Kr) Cr; B = Y' + 2(1 - Kb) Cb; G = (Y' - Kr R - Kb B) / Kg.
    const double rCr = 2.0 * (1.0 - w.kr);
    const double bCb = 2.0 * (1.0 - w.kb);
    const double values[3][3] = {
        {1.0, 0.0, rCr},
        {1.0, -w.kb * bCb / w.kg(), -w.kr * rCr / w.kg()},
        {1.0, bCb, 0.0},
    };
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) {
            t.matrix[row][column] = float(values[row][column]);
        }
    }
    return t;
}

void validateFrame(const YuvFrame& frame) {
    if (frame.width <= 0 || frame.height <= 0) {
        fail(Errc::BadAsset, "decoded frame has an invalid size ", frame.width, " x ", frame.height);
    }
    if (frame.bitDepth != 8 && frame.bitDepth != 10) {
        fail(Errc::BadAsset, "decoded frame has an unsupported bit depth ", frame.bitDepth);
    }
    for (int plane = 0; plane < 3; ++plane) {
        const size_t samples = size_t(frame.planeWidth(plane)) * size_t(frame.planeHeight(plane));
        const size_t held = frame.bitDepth > 8 ? frame.planes16[plane].size() : frame.planes8[plane].size();
        if (held != samples) {
            fail(Errc::BadAsset, "decoded frame plane ", plane, " holds ", held, " samples, expected ",
                 samples);
        }
    }
}

ImageRGBA8 yuvToRgb(const YuvFrame& frame, YuvMatrix matrix, YuvRange range) {
    validateFrame(frame);
    const YuvToRgbTransform t = yuvToRgbTransform(matrix, range, frame.bitDepth);
    ImageRGBA8 image(frame.width, frame.height);
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const float luma = (float(sample(frame, 0, x, y)) - t.yOffset) * t.yScale;
            const float cb = (float(chromaTimes16(frame, 1, x, y)) * (1.0f / 16.0f) - t.cOffset) * t.cScale;
            const float cr = (float(chromaTimes16(frame, 2, x, y)) * (1.0f / 16.0f) - t.cOffset) * t.cScale;
            uint8_t* p = image.pixel(x, y);
            for (int c = 0; c < 3; ++c) {
                p[c] = toByte(t.matrix[c][0] * luma + t.matrix[c][1] * cb + t.matrix[c][2] * cr);
            }
        }
    }
    return image;
}

} // namespace lf::codec
