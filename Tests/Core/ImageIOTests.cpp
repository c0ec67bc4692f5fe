#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/TestFiles.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

ImageRGBA8 patternImage(int width, int height) {
    ImageRGBA8 image(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = std::uint8_t(x * 37 + y);
            p[1] = std::uint8_t(y * 11);
            p[2] = std::uint8_t(x ^ y);
            p[3] = std::uint8_t(255 - x);
        }
    }
    return image;
}

} // namespace

TEST_CASE("ImageIO: PNG round trip keeps every RGBA byte", "[core][imageio]") {
    const auto folder = test::freshFolder("imageio-png-roundtrip");
    const ImageRGBA8 image = patternImage(13, 7);
    writePng(folder / "a.png", image);
    const ImageRGBA8 loaded = loadImage(folder / "a.png");
    CHECK(loaded.width == 13);
    CHECK(loaded.height == 7);
    CHECK(loaded.rgba == image.rgba);
    const ImageFileInfo info = probeImage(folder / "a.png");
    CHECK(info.format == ImageFileFormat::Png);
    CHECK(info.width == 13);
    CHECK(info.height == 7);
    CHECK(test::temporaryFileCount(folder) == 0);
}

TEST_CASE("ImageIO: float PNG is clamped, NaN is 0, one channel is grey", "[core][imageio]") {
    const auto folder = test::freshFolder("imageio-png-float");
    ImageF rgb(3, 1, 3);
    rgb.data = {-0.5f, 0.5f, 2.0f, 1.0f, 0.0f, std::numeric_limits<float>::quiet_NaN(), 0.2f, 0.4f, 0.6f};
    writePng(folder / "rgb.png", rgb);
    const ImageRGBA8 loaded = loadImage(folder / "rgb.png");
    CHECK(std::vector<int>(loaded.rgba.begin(), loaded.rgba.end()) ==
          std::vector<int>{0, 128, 255, 255, 255, 0, 0, 255, 51, 102, 153, 255});

    ImageF grey(2, 1, 1);
    grey.data = {0.0f, 1.0f};
    writePng(folder / "grey.png", grey);
    const ImageRGBA8 greyLoaded = loadImage(folder / "grey.png");
    CHECK(std::vector<int>(greyLoaded.rgba.begin(), greyLoaded.rgba.end()) ==
          std::vector<int>{0, 0, 0, 255, 255, 255, 255, 255});

    CHECK_THROWS_WITH(writePng(folder / "two.png", ImageF(2, 2, 2)), Contains("1, 3 or 4 channels"));
}

TEST_CASE("ImageIO: bad image files give errors naming the file and the problem", "[core][imageio]") {
    const auto folder = test::freshFolder("imageio-bad-files");
    CHECK_THROWS_WITH(loadImage(folder / "missing.png"),
                      Contains("missing.png") && Contains("does not exist"));
    CHECK_THROWS_WITH(loadImage(folder), Contains("is a folder"));

    test::writeText(folder / "text.png", "this is not an image");
    CHECK_THROWS_WITH(loadImage(folder / "text.png"),
                      Contains("text.png") && Contains("unsupported image format"));
    test::writeText(folder / "bitmap.png", "BM\x3a\0\0\0\0\0\0\0\x36\0\0\0");
    CHECK_THROWS_WITH(probeImage(folder / "bitmap.png"), Contains("unsupported image format"));
    test::writeBytes(folder / "empty.png", {});
    CHECK_THROWS_WITH(loadImage(folder / "empty.png"), Contains("unsupported image format"));

    // A valid header followed by nothing: the header probe passes, decoding does not.
    test::writeBytes(folder / "truncated.png", test::pngHeaderOnly(8, 8));
    CHECK_NOTHROW(probeImage(folder / "truncated.png"));
    CHECK_THROWS_WITH(loadImage(folder / "truncated.png"),
                      Contains("truncated.png") && Contains("corrupt PNG"));

    auto corruptJpeg = std::vector<std::uint8_t>{0xff, 0xd8, 0xff, 0xe0, 0x00, 0x02, 0x12, 0x34};
    test::writeBytes(folder / "corrupt.jpg", corruptJpeg);
    CHECK_THROWS_WITH(loadImage(folder / "corrupt.jpg"), Contains("corrupt.jpg") && Contains("corrupt JPEG"));

    test::writeBytes(folder / "huge.png", test::pngHeaderOnly(20000, 16));
    CHECK_THROWS_WITH(loadImage(folder / "huge.png"), Contains("huge.png") && Contains("20000 x 16"));
    CHECK_THROWS_WITH(probeImage(folder / "huge.png"), Contains("16384 px a side"));
}

TEST_CASE("ImageIO: writes are atomic and leave no temporary behind", "[core][imageio]") {
    const auto folder = test::freshFolder("imageio-atomic");
    const ImageRGBA8 first = patternImage(4, 4);
    writePng(folder / "a.png", first);
    const ImageRGBA8 second(5, 3);
    writePng(folder / "a.png", second);
    CHECK(loadImage(folder / "a.png").width == 5);
    CHECK(test::temporaryFileCount(folder) == 0);

    // Renaming onto a folder fails after the temporary was written: it must be cleaned up.
    std::filesystem::create_directories(folder / "occupied.png" / "child");
    CHECK_THROWS_WITH(writePng(folder / "occupied.png", first),
                      Contains("cannot write") && Contains("occupied.png"));
    CHECK(test::temporaryFileCount(folder) == 0);

    // A folder that does not exist: nothing can be created, nothing is left.
    CHECK_THROWS_WITH(writePng(folder / "nowhere" / "a.png", first), Contains("cannot write"));
    CHECK_FALSE(std::filesystem::exists(folder / "nowhere"));
}

TEST_CASE("ImageIO: false colour uses turbo from blue to red and paints NaN black", "[core][imageio]") {
    ImageF map(5, 1, 1);
    map.data = {1.0f, 5.0f, 10.0f, std::numeric_limits<float>::quiet_NaN(), 42.0f};
    const ImageRGBA8 colours = falseColour(map, 0.0f, 10.0f);
    const std::uint8_t* low = colours.pixel(0, 0);
    const std::uint8_t* middle = colours.pixel(1, 0);
    const std::uint8_t* high = colours.pixel(2, 0);
    CHECK(low[2] > 2 * low[0]);   // blue near the low end (turbo(0) itself is near black)
    CHECK(high[0] > 4 * high[2]); // dark red end
    CHECK(middle[1] > 200);       // bright green middle
    CHECK(colours.pixel(3, 0)[0] == 0);
    CHECK(colours.pixel(3, 0)[1] == 0);
    CHECK(colours.pixel(3, 0)[2] == 0);
    CHECK(std::equal(high, high + 4, colours.pixel(4, 0))); // clamped above max
    for (int x = 0; x < 5; ++x) {
        CHECK(colours.pixel(x, 0)[3] == 255);
    }
    // A constant map (max == min) is the middle colour, not an error.
    const ImageRGBA8 flat = falseColour(map, 3.0f, 3.0f);
    CHECK(std::equal(middle, middle + 4, flat.pixel(0, 0)));
    CHECK_THROWS_WITH(falseColour(ImageF(2, 2, 3), 0.0f, 1.0f), Contains("1-channel"));
}
