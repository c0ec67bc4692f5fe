#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/TestFiles.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <cstring>
#include <string>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

// The bytes of a PFM file with the given header and floats in the given byte order.
std::vector<std::uint8_t> pfmBytes(const std::string& header, const std::vector<float>& values,
                                   bool littleEndian) {
    std::vector<std::uint8_t> bytes(header.begin(), header.end());
    for (float value : values) {
        const auto bits = std::bit_cast<std::uint32_t>(value);
        for (int b = 0; b < 4; ++b) {
            const int shift = littleEndian ? 8 * b : 8 * (3 - b);
            bytes.push_back(std::uint8_t(bits >> shift));
        }
    }
    return bytes;
}

} // namespace

TEST_CASE("PFM: writes the documented bytes, bottom row first, little-endian", "[core][pfm]") {
    const auto folder = test::freshFolder("pfm-write-bytes");
    ImageF image(2, 2, 1);
    image.at(0, 0) = 1.0f; // top row
    image.at(1, 0) = 2.0f;
    image.at(0, 1) = 3.0f; // bottom row
    image.at(1, 1) = 4.0f;
    writePfm(folder / "a.pfm", image);
    CHECK(test::readBytes(folder / "a.pfm") == pfmBytes("Pf\n2 2\n-1\n", {3.0f, 4.0f, 1.0f, 2.0f}, true));
    CHECK(test::temporaryFileCount(folder) == 0);
}

TEST_CASE("PFM: reads hand-written files of either endianness with rows bottom to top", "[core][pfm]") {
    const auto folder = test::freshFolder("pfm-read-hand");
    // 3 channels, 1 x 2: the file's first row is the image's bottom row.
    test::writeBytes(folder / "little.pfm",
                     pfmBytes("PF\n1 2\n-1.0\n", {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f}, true));
    test::writeBytes(folder / "big.pfm",
                     pfmBytes("PF\n1 2\n1.0\n", {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f}, false));
    for (const char* name : {"little.pfm", "big.pfm"}) {
        INFO(name);
        const ImageF image = readPfm(folder / name);
        REQUIRE(image.width == 1);
        REQUIRE(image.height == 2);
        REQUIRE(image.channels == 3);
        CHECK(image.at(0, 0, 0) == 0.4f);
        CHECK(image.at(0, 0, 2) == 0.6f);
        CHECK(image.at(0, 1, 0) == 0.1f);
        CHECK(image.at(0, 1, 1) == 0.2f);
    }
}

TEST_CASE("PFM: round trip of 1 and 3 channels is bit exact", "[core][pfm]") {
    const auto folder = test::freshFolder("pfm-roundtrip");
    for (int channels : {1, 3}) {
        ImageF image(7, 5, channels);
        for (std::size_t i = 0; i < image.data.size(); ++i) {
            image.data[i] = float(i) * 0.37f - 3.0f;
        }
        image.data[3] = std::numeric_limits<float>::infinity();
        writePfm(folder / "a.pfm", image);
        const ImageF loaded = readPfm(folder / "a.pfm");
        CHECK(loaded.width == 7);
        CHECK(loaded.height == 5);
        CHECK(loaded.channels == channels);
        CHECK(loaded.data == image.data);
    }
    CHECK_THROWS_WITH(writePfm(folder / "b.pfm", ImageF(2, 2, 4)), Contains("1 or 3 channels"));
    CHECK_FALSE(std::filesystem::exists(folder / "b.pfm"));
}

TEST_CASE("PFM: malformed headers and truncated data are rejected naming the problem", "[core][pfm]") {
    const auto folder = test::freshFolder("pfm-malformed");
    const std::vector<float> four = {1, 2, 3, 4};
    struct Case {
        std::vector<std::uint8_t> bytes;
        const char* message;
    };
    const std::vector<Case> cases = {
        {pfmBytes("P6\n2 2\n-1\n", four, true), "not a PFM file"},
        {pfmBytes("Pf\n0 2\n-1\n", {}, true), "width '0'"},
        {pfmBytes("Pf\n2 x\n-1\n", four, true), "height 'x'"},
        {pfmBytes("Pf\n99999 1\n-1\n", four, true), "width '99999'"},
        {pfmBytes("Pf\n2 2\n0\n", four, true), "scale '0'"},
        {pfmBytes("Pf\n2 2\nabc\n", four, true), "scale 'abc'"},
        {pfmBytes("Pf\n2 2\n-1\n", {1, 2, 3}, true), "needs 16 data bytes, the file has 12"},
        {pfmBytes("Pf\n2 2\n-1\n", {1, 2, 3, 4, 5}, true), "the file has 20"},
        {pfmBytes("Pf2 2\n-1\n", four, true), "white space before the width"},
        {pfmBytes("Pf\n2 2\n-1", {}, true), "line break after the scale"},
    };
    for (const Case& c : cases) {
        INFO(c.message);
        test::writeBytes(folder / "bad.pfm", c.bytes);
        CHECK_THROWS_WITH(readPfm(folder / "bad.pfm"), Contains("bad.pfm") && Contains(c.message));
    }
    CHECK_THROWS_WITH(readPfm(folder / "missing.pfm"), Contains("does not exist"));
}
