// lf_video_file: frames written to an MP4 come back in order and size, close to what was written; bad sizes
// are refused before anything is written, and an unfinished video leaves no file.
#include "Codec/VideoFileReader.hpp"
#include "Codec/VideoFileWriter.hpp"
#include "Core/Metrics.hpp"
#include "Core/TestFiles.hpp"

#include <catch2/catch.hpp>

using namespace lf;

namespace {

// A gradient with a bright square at `x`, so frames differ where the square is.
ImageRGBA8 frameWithSquare(int width, int height, int x) {
    ImageRGBA8 image(width, height);
    for (int py = 0; py < height; ++py)
        for (int px = 0; px < width; ++px) {
            std::uint8_t* p = image.pixel(px, py);
            const bool square = px >= x && px < x + 16 && py >= 8 && py < 24;
            p[0] = square ? 240 : std::uint8_t(px * 2);
            p[1] = square ? 240 : std::uint8_t(py * 3);
            p[2] = 64;
        }
    return image;
}

} // namespace

TEST_CASE("an MP4 written frame by frame reads back in order", "[codec][video]") {
    const auto root = test::freshFolder("video-file");
    const auto file = root / "frames.mp4";
    std::vector<ImageRGBA8> written;
    {
        codec::VideoFileWriter writer(file, 64, 48, 24);
        for (int i = 0; i < 5; ++i) {
            written.push_back(frameWithSquare(64, 48, 4 + 8 * i));
            writer.add(written.back());
        }
        CHECK(writer.frameCount() == 5);
        CHECK_FALSE(std::filesystem::exists(file)); // written beside it until finished
        writer.finish();
    }
    const std::vector<ImageRGBA8> frames = codec::readVideoFrames(file);
    REQUIRE(frames.size() == written.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
        INFO("frame " << i);
        CHECK(frames[i].width == 64);
        CHECK(frames[i].height == 48);
        const double same = psnr(toFloat(frames[i]), toFloat(written[i]));
        CHECK(same > 30.0);
        CHECK(same > psnr(toFloat(frames[i]), toFloat(written[(i + 2) % written.size()])) + 3.0);
    }
}

TEST_CASE("video files: bad sizes are refused, an unfinished one leaves nothing", "[codec][video]") {
    const auto root = test::freshFolder("video-file-errors");
    CHECK_THROWS_WITH(codec::VideoFileWriter(root / "odd.mp4", 63, 48, 24), Catch::Contains("must be even"));
    {
        codec::VideoFileWriter writer(root / "left.mp4", 64, 48, 24);
        writer.add(frameWithSquare(64, 48, 0));
        CHECK_THROWS_WITH(writer.add(frameWithSquare(32, 48, 0)), Catch::Contains("frame of 32x48"));
    }
    CHECK(std::filesystem::is_empty(root));
    CHECK_THROWS_WITH(codec::readVideoFrames(root / "none.mp4"), Catch::Contains("none.mp4"));
}
