// The GPU YUV -> RGB pass against the CPU reference (codec::yuvToRgb), on lavapipe with validation on:
// every format the codecs decode, odd sizes, both matrices and ranges, and a really decoded view.
#include "CodecFixtures.hpp"

#include "Codec/GpuYuvToRgb.hpp"
#include "Core/Error.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Gpu/Transfer.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>

using namespace lf;
using namespace lf::codec;

namespace {

ImageRGBA8 crop(const ImageRGBA8& image, int width, int height) {
    ImageRGBA8 out(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::memcpy(out.pixel(x, y), image.pixel(x, y), 4);
        }
    }
    return out;
}

gpu::Image makeTarget(gpu::Context& context, int width, int height) {
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(width);
    desc.height = std::uint32_t(height);
    desc.layers = 2;
    desc.arrayView = true;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    desc.name = "yuv test target";
    return gpu::Image(context, desc);
}

// Largest channel difference and how many channels differ at all.
std::pair<int, size_t> compare(const ImageRGBA8& a, const ImageRGBA8& b) {
    int worst = 0;
    size_t differing = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        const int d = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
        worst = std::max(worst, d);
        differing += d != 0 ? 1 : 0;
    }
    return {worst, differing};
}

} // namespace

TEST_CASE("GPU YUV -> RGB matches the CPU reference within 1 LSB", "[codec][gpu]") {
    gpu::Context context(test::testContextOptions());
    GpuYuvToRgb converter(context);
    struct Case {
        ChromaFormat chroma;
        int bitDepth;
        YuvMatrix matrix;
        YuvRange range;
        int width, height;
    };
    const Case cases[] = {
        {ChromaFormat::Yuv420, 8, YuvMatrix::Bt709, YuvRange::Limited, 64, 64},
        {ChromaFormat::Yuv420, 8, YuvMatrix::Bt601, YuvRange::Full, 37, 21}, // odd: chroma rounds up
        {ChromaFormat::Yuv444, 8, YuvMatrix::Bt709, YuvRange::Full, 40, 24},
        {ChromaFormat::Yuv420, 10, YuvMatrix::Bt709, YuvRange::Limited, 33, 18},
        {ChromaFormat::Yuv444, 10, YuvMatrix::Bt601, YuvRange::Limited, 64, 64},
    };
    for (const Case& c : cases) {
        INFO(int(c.chroma) << " " << c.bitDepth << "-bit " << c.width << " x " << c.height);
        const YuvFrame frame = rgbToYuv(crop(test::codecViews()[6], c.width, c.height),
                                        YuvFormat{c.chroma, c.bitDepth, c.matrix, c.range});
        gpu::Image target = makeTarget(context, c.width, c.height);
        converter.convert(frame, c.matrix, c.range, target, 1);
        const ImageRGBA8 gpu = gpu::readbackRGBA8(context, target, 1);
        const ImageRGBA8 cpu = yuvToRgb(frame, c.matrix, c.range);
        const auto [worst, differing] = compare(gpu, cpu);
        CHECK(worst <= 1);
        CHECK(differing <= cpu.rgba.size() / 100); // rounding ties only
    }
    test::requireNoValidationErrors(context);
}

TEST_CASE("A decoded view converted on the GPU is the CPU's view", "[codec][gpu]") {
    gpu::Context context(test::testContextOptions());
    GpuYuvToRgb converter(context);
    EncodeSettings settings;
    const EncodedStream stream = test::encodeTestGrid(settings);
    const YuvFrame frame = test::makeDecoder(stream)->decode(17);
    gpu::Image target = makeTarget(context, frame.width, frame.height);
    converter.convert(frame, stream.description.matrix, stream.description.range, target, 0);
    const ImageRGBA8 gpu = gpu::readbackRGBA8(context, target, 0);
    CHECK(compare(gpu, test::toRgb(frame, stream.description)).first <= 1);
    CHECK(test::psnrRgb(gpu, test::codecViews()[17]) > 27.0);

    // Wrong targets are refused before anything is recorded.
    gpu::Image small = makeTarget(context, 32, 32);
    CHECK_THROWS_AS(converter.convert(frame, stream.description.matrix, stream.description.range, small, 0),
                    Error);
    CHECK_THROWS_AS(converter.convert(frame, stream.description.matrix, stream.description.range, target, 2),
                    Error);
    test::requireNoValidationErrors(context);
}
