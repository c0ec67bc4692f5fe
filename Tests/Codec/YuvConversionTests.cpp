// RGB <-> Y'CbCr: code values of known colours, round trips, 4:2:0 plane sizes, and bad frames.
#include "CodecFixtures.hpp"

#include "Core/Error.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace lf;
using namespace lf::codec;

namespace {

ImageRGBA8 flat(int width, int height, uint8_t r, uint8_t g, uint8_t b) {
    ImageRGBA8 image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            uint8_t* p = image.pixel(x, y);
            p[0] = r;
            p[1] = g;
            p[2] = b;
        }
    }
    return image;
}

int sampleAt(const YuvFrame& frame, int plane) {
    return frame.bitDepth > 8 ? frame.planes16[plane][0] : frame.planes8[plane][0];
}

int maxAbsDifference(const ImageRGBA8& a, const ImageRGBA8& b) {
    int worst = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    }
    return worst;
}

} // namespace

TEST_CASE("Black, white and grey map to the standard code values", "[codec][yuv]") {
    struct Case {
        YuvRange range;
        int bitDepth;
        int black, white, chroma;
    };
    const Case c =
        GENERATE(Case{YuvRange::Limited, 8, 16, 235, 128}, Case{YuvRange::Full, 8, 0, 255, 128},
                 Case{YuvRange::Limited, 10, 64, 940, 512}, Case{YuvRange::Full, 10, 0, 1023, 512});
    const YuvMatrix matrix = GENERATE(YuvMatrix::Bt601, YuvMatrix::Bt709);
    const YuvFormat format{ChromaFormat::Yuv420, c.bitDepth, matrix, c.range};
    const YuvFrame black = rgbToYuv(flat(4, 4, 0, 0, 0), format);
    const YuvFrame white = rgbToYuv(flat(4, 4, 255, 255, 255), format);
    CHECK(sampleAt(black, 0) == c.black);
    CHECK(sampleAt(white, 0) == c.white);
    for (int plane = 1; plane < 3; ++plane) {
        CHECK(sampleAt(black, plane) == c.chroma);
        CHECK(sampleAt(white, plane) == c.chroma);
    }
    // Pure red: Cr at its maximum (limited 240 << (n - 8), full 2^n - 1 rounded), Y = Kr of the range.
    const YuvFrame red = rgbToYuv(flat(2, 2, 255, 0, 0), format);
    const double kr = matrix == YuvMatrix::Bt601 ? 0.299 : 0.2126;
    const double step = double(1 << (c.bitDepth - 8));
    const double yExpected =
        c.range == YuvRange::Limited ? 16 * step + 219 * step * kr : ((1 << c.bitDepth) - 1) * kr;
    CHECK(std::abs(sampleAt(red, 0) - yExpected) <= 0.5);
    CHECK(sampleAt(red, 2) == (c.range == YuvRange::Limited ? int(240 * step) : (1 << c.bitDepth) - 1));
}

TEST_CASE("RGB -> YUV 4:4:4 -> RGB is within the quantisation of the code values", "[codec][yuv]") {
    const ImageRGBA8& view = test::codecViews()[7];
    for (const int bitDepth : {8, 10}) {
        for (const YuvRange range : {YuvRange::Limited, YuvRange::Full}) {
            const YuvFormat format{ChromaFormat::Yuv444, bitDepth, YuvMatrix::Bt709, range};
            const ImageRGBA8 back = yuvToRgb(rgbToYuv(view, format), format.matrix, format.range);
            INFO("bit depth " << bitDepth << ", range " << int(range));
            // 8-bit limited range has fewer code values than RGB: up to 2 LSB; 10-bit keeps every value.
            CHECK(maxAbsDifference(back, view) <= (bitDepth == 8 ? 2 : 1));
            if (bitDepth == 10) {
                CHECK(back.rgba == view.rgba);
            }
        }
    }
}

TEST_CASE("4:2:0 halves the chroma planes (rounding up) and keeps flat colours", "[codec][yuv]") {
    const YuvFormat format{ChromaFormat::Yuv420, 8, YuvMatrix::Bt709, YuvRange::Limited};
    const YuvFrame frame = rgbToYuv(flat(7, 5, 40, 120, 200), format);
    CHECK(frame.planeWidth(0) == 7);
    CHECK(frame.planeWidth(1) == 4);
    CHECK(frame.planeHeight(2) == 3);
    CHECK(frame.planes8[1].size() == 12);
    CHECK(frame.byteSize() == 35 + 2 * 12);
    const ImageRGBA8 back = yuvToRgb(frame, format.matrix, format.range);
    CHECK(maxAbsDifference(back, flat(7, 5, 40, 120, 200)) <= 2);

    // A textured view loses chroma detail but stays close.
    const ImageRGBA8& view = test::codecViews()[0];
    CHECK(test::psnrRgb(yuvToRgb(rgbToYuv(view, format), format.matrix, format.range), view) > 35.0);
}

TEST_CASE("Frames whose planes do not match their fields are refused", "[codec][yuv]") {
    const YuvFormat format{ChromaFormat::Yuv420, 8, YuvMatrix::Bt709, YuvRange::Limited};
    YuvFrame frame = rgbToYuv(flat(4, 4, 1, 2, 3), format);
    frame.planes8[2].pop_back();
    CHECK_THROWS_AS(yuvToRgb(frame, format.matrix, format.range), Error);
    frame = rgbToYuv(flat(4, 4, 1, 2, 3), format);
    frame.bitDepth = 10;
    CHECK_THROWS_AS(yuvToRgb(frame, format.matrix, format.range), Error);
    CHECK_THROWS_AS(rgbToYuv(ImageRGBA8(), format), Error);
    CHECK_THROWS_AS(
        rgbToYuv(flat(2, 2, 0, 0, 0), YuvFormat{ChromaFormat::Yuv420, 12, YuvMatrix::Bt709, YuvRange::Full}),
        Error);
}
