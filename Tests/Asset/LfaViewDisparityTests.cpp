// Version 1.2 of the .lfa format: the view-disparity section (each view's own disparity, lossless codes or
// a grey single-I video). Files without it stay 1.1; every malformed, truncated, wrong-count, wrong-size or
// bad-CRC section is refused naming the file and the field.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaSections.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Core/Error.hpp"
#include "LfaFixtures.hpp"

#include <catch2/catch.hpp>

namespace lf {
namespace {

std::string errorOf(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

lfa::Contents withDisparity(int columns = 3, int rows = 2, int divisor = 1) {
    lfa::Contents contents = test::syntheticContents(columns, rows);
    contents.viewDisparity = test::syntheticViewDisparity(
        contents.metadata.grid, contents.metadata.stream.referenceView, {}, divisor);
    return contents;
}

// Opens the file and reads and decodes every view-disparity map (what a player does at load).
void readAll(std::vector<std::uint8_t> bytes) {
    const lfa::Reader reader = lfa::Reader::fromBytes(std::move(bytes), "bad.lfa");
    for (std::uint32_t i = 0; i < reader.packetCount(); ++i) {
        reader.packet(i);
    }
    const lfa::CodedMaps& maps = reader.viewDisparity();
    for (std::uint32_t i = 0; i < maps.packets.size(); ++i) {
        lfa::decodeLosslessMap(reader.viewDisparityPacket(i), maps, "map");
    }
}

// The section with the u32 at `offset` replaced and its table CRC fixed, decoded: the check behind the CRC.
std::string patchedError(const lfa::Contents& contents, std::size_t offset, std::uint32_t value) {
    const GridMetadata& grid = contents.metadata.grid;
    const auto section = lfa::CodedMapSection::ViewDisparity;
    std::vector<std::uint8_t> bytes = lfa::encodeCodedMaps(*contents.viewDisparity, grid, section);
    if (offset == 24) { // the codec, chroma, bit depth and divisor bytes
        for (int i = 0; i < 4; ++i) {
            bytes[offset + std::size_t(i)] = std::uint8_t(value >> (8 * i));
        }
    } else {
        test::putU32(bytes, offset, value);
    }
    const std::size_t tableEnd =
        lfa::kCodedMapHeaderSize + 4 + contents.viewDisparity->packets.size() * lfa::kCodedMapEntrySize;
    std::vector<std::uint8_t> zeroed(bytes.begin(), bytes.begin() + std::ptrdiff_t(tableEnd));
    test::putU32(zeroed, 36, 0);
    test::putU32(bytes, 36, lfa::crc32(zeroed));
    return errorOf([&] { lfa::decodeCodedMaps(bytes, bytes.size(), grid, nullptr, "bad.lfa", section); });
}

} // namespace

TEST_CASE("lfa 1.2: view disparity round trips, and files without it stay 1.1", "[lfa]") {
    const lfa::Contents contents = withDisparity();
    const std::vector<std::uint8_t> file = lfa::serialize(contents);
    const lfa::Reader reader = lfa::Reader::fromBytes(file);
    CHECK(reader.minorVersion() == 2);
    REQUIRE(reader.hasViewDisparity());
    const lfa::CodedMaps& maps = reader.viewDisparity();
    CHECK(maps.lossless);
    CHECK(maps.stream.bitDepth == 8);
    CHECK(maps.divisor == 1);
    CHECK(maps.stream.referenceView == contents.metadata.stream.referenceView);
    REQUIRE(maps.packets.size() == 6);
    for (std::uint32_t i = 0; i < maps.packets.size(); ++i) {
        CHECK(reader.viewDisparityPacket(i) == contents.viewDisparity->packets[i].bytes);
        CHECK(maps.packets[i].info.type == codec::FrameType::Intra);
        CHECK(maps.packets[i].info.dependsOn == -1);
    }
    // A map decodes to its codes' values: the ramp within half a code, the far corner at code 0 (code min).
    const ImageF map = lfa::decodeLosslessMap(reader.viewDisparityPacket(1), maps, "map");
    const float halfCode = 0.5f * (maps.codeMax - maps.codeMin) / 255.0f;
    const std::uint32_t view = maps.packets[1].info.view;
    CHECK(map.data[0] == maps.codeMin);
    CHECK(std::abs(map.data[5] - (-1.5f + 0.5f + 0.05f * float(view))) <= halfCode + 1e-6f);

    const lfa::Reader without = lfa::Reader::fromBytes(lfa::serialize(test::syntheticContents()));
    CHECK(without.minorVersion() == 1);
    CHECK_FALSE(without.hasViewDisparity());
    CHECK_THAT(errorOf([&] { without.viewDisparity(); }), Catch::Contains("holds no per-view disparity"));
}

TEST_CASE("lfa 1.2: lossless maps are exact on their codes at every bit depth and divisor", "[lfa]") {
    for (const int bits : {8, 10, 12}) {
        for (const int divisor : {1, 3}) {
            lfa::Contents contents = withDisparity(3, 2, divisor);
            lfa::CodedMaps& maps = *contents.viewDisparity;
            maps.stream.bitDepth = bits;
            ImageF map(maps.stream.width, maps.stream.height, 1);
            for (std::size_t i = 0; i < map.data.size(); ++i) {
                map.data[i] = -3.0f + 0.37f * float(i % 7) + (i % 5 == 0 ? 4.0f : 0.0f); // edges, clamps
            }
            for (codec::EncodedPacket& packet : maps.packets) {
                packet.bytes = lfa::encodeLosslessMap(map, maps);
                packet.info.size = std::uint32_t(packet.bytes.size());
            }
            const lfa::Reader reader = lfa::Reader::fromBytes(lfa::serialize(contents));
            CHECK(reader.viewDisparity().stream.bitDepth == bits);
            CHECK(reader.viewDisparity().divisor == divisor);
            const ImageF back = lfa::decodeLosslessMap(reader.viewDisparityPacket(2), maps, "map");
            CHECK(back.data == lfa::mapValues(lfa::mapCodes(map, maps), maps).data);
        }
    }
}

TEST_CASE("lfa 1.2: malformed view-disparity sections are refused by name", "[lfa][corrupt]") {
    const lfa::Contents contents = withDisparity();
    const GridMetadata& grid = contents.metadata.grid;
    SECTION("fields behind the table CRC") {
        CHECK_THAT(patchedError(contents, 0, 4), Catch::Contains("view-disparity section: 4 x 2 views do not "
                                                                 "match the 3 x 2 grid"));
        CHECK_THAT(
            patchedError(contents, 8, 8),
            Catch::Contains("bad.lfa: view-disparity section: map size 8 x 8 is not the view size 16 x 8 "
                            "/ divisor 1"));
        CHECK_THAT(patchedError(contents, 8, 17),
                   Catch::Contains("map size 17 x 8 must be within the view size"));
        CHECK_THAT(patchedError(contents, 28, 6), Catch::Contains("reference view 6 is outside the 6 views"));
        CHECK_THAT(patchedError(contents, 32, 5), Catch::Contains("5 packets, the 6 views need 6"));
        // codec, chroma, bit depth, divisor
        CHECK_THAT(patchedError(contents, 24, 0x01080009u), Catch::Contains("codec has the unknown value 9"));
        CHECK_THAT(patchedError(contents, 24, 0x01080203u),
                   Catch::Contains("chroma format has the value 2 (lossless maps have none: 0)"));
        CHECK_THAT(patchedError(contents, 24, 0x01090003u),
                   Catch::Contains("bit depth 9 is not 8, 10 or 12"));
        CHECK_THAT(patchedError(contents, 24, 0x010c0201u), Catch::Contains("bit depth 12 is not 8 or 10"));
        CHECK_THAT(patchedError(contents, 24, 0x00080003u), Catch::Contains("/ divisor 0 (1..16"));
        CHECK_THAT(patchedError(contents, 24, 0x02080003u), Catch::Contains("/ divisor 2 (1..16"));
    }
    SECTION("entries") {
        lfa::CodedMaps maps = *contents.viewDisparity;
        const auto decode = [&](const lfa::CodedMaps& m) {
            const auto section = lfa::CodedMapSection::ViewDisparity;
            const std::vector<std::uint8_t> bytes = lfa::encodeCodedMaps(m, grid, section);
            return errorOf(
                [&] { lfa::decodeCodedMaps(bytes, bytes.size(), grid, nullptr, "bad.lfa", section); });
        };
        std::swap(maps.packets[1], maps.packets[2]);
        CHECK_THAT(decode(maps), Catch::Contains("out of ascending order"));
        maps = *contents.viewDisparity;
        maps.packets.pop_back();
        CHECK_THAT(decode(maps), Catch::Contains("5 packets, the 6 views need 6"));
        maps = *contents.viewDisparity;
        maps.packets[2].info.view = maps.packets[1].info.view;
        CHECK_THAT(decode(maps), Catch::Contains("has a second packet"));
    }
    SECTION("the writer refuses what the reader would") {
        lfa::Contents bad = contents;
        bad.viewDisparity->divisor = 2;
        CHECK_THAT(
            errorOf([&] { lfa::serialize(bad); }),
            Catch::Contains("view disparity: map size 16 x 8 is not the view size 16 x 8 / divisor 2"));
        bad = contents;
        bad.viewDisparity->stream.bitDepth = 12;
        bad.viewDisparity->lossless = false;
        CHECK_THAT(errorOf([&] { lfa::serialize(bad); }),
                   Catch::Contains("12-bit codes (8 or 10 are stored)"));
        bad = contents;
        bad.viewDisparity->stream.codecPrivate = {1};
        CHECK_THAT(errorOf([&] { lfa::serialize(bad); }),
                   Catch::Contains("lossless maps have no codec private"));
    }
    SECTION("checksums, truncation and corrupt packets") {
        const std::vector<std::uint8_t> good = lfa::serialize(contents);
        const lfa::Header header = lfa::decodeHeader(good, good.size(), "x");
        std::vector<std::uint8_t> table = good;
        table[header.viewDisparityOffset + 17] ^= 0x40; // inside code min
        CHECK_THAT(errorOf([&] { lfa::Reader::fromBytes(table, "bad.lfa"); }),
                   Catch::Contains("bad.lfa: view-disparity section: table checksum mismatch"));
        std::vector<std::uint8_t> packet = good;
        packet[good.size() - 3] ^= 0x40; // inside the last map
        const lfa::Reader reader = lfa::Reader::fromBytes(packet, "bad.lfa");
        CHECK_THAT(errorOf([&] { reader.viewDisparityPacket(5); }),
                   Catch::Contains("bad.lfa: view-disparity packet 5 (view 5) checksum mismatch"));
        CHECK(reader.viewDisparityPacket(4) == contents.viewDisparity->packets[4].bytes);
        // A packet whose bytes are not its map (right CRC, wrong content): the inflate names it.
        lfa::Contents swapped = contents;
        swapped.viewDisparity->packets[1].bytes = {1, 2, 3};
        swapped.viewDisparity->packets[1].info.size = 3;
        const lfa::Reader wrong = lfa::Reader::fromBytes(lfa::serialize(swapped), "bad.lfa");
        CHECK_THAT(errorOf([&] {
                       lfa::decodeLosslessMap(wrong.viewDisparityPacket(1), wrong.viewDisparity(),
                                              "bad.lfa: view 1");
                   }),
                   Catch::Contains("bad.lfa: view 1"));
        // The flag without the section, and the section in a 1.1 file (bit 3 unknown there).
        lfa::Header h = header;
        h.flags = 0;
        std::vector<std::uint8_t> cleared = good;
        const std::vector<std::uint8_t> encoded = lfa::encodeHeader(h);
        std::copy(encoded.begin(), encoded.end(), cleared.begin());
        CHECK_THAT(errorOf([&] { lfa::Reader::fromBytes(cleared, "bad.lfa"); }),
                   Catch::Contains("the view-disparity section flag and the view-disparity section size"));
        test::Tamper old; // a 1.1 header (16 bytes shorter, so every section moves up) with flag bit 3
        old.header = [](lfa::Header& hh) {
            test::olderHeader(hh, 1, lfa::kHeaderSizeV1_1);
            hh.flags |= lfa::kFlagViewDisparity;
        };
        CHECK_THAT(errorOf([&] {
                       lfa::Reader::fromBytes(test::buildFile(test::syntheticContents(), old), "bad.lfa");
                   }),
                   Catch::Contains("unknown header flags 0x8 for an asset of version 1.1"));
    }
}

TEST_CASE("lfa 1.2: every truncation and single-byte flip of a file with view disparity is refused",
          "[lfa][corrupt]") {
    const std::vector<std::uint8_t> file = lfa::serialize(withDisparity());
    const test::Refusals refused = test::refusedCorruptions(file, readAll);
    CHECK(refused.truncations == file.size());
    CHECK(refused.flips == file.size());
}

TEST_CASE("lfa 1.2: a partial cook holds its shard's views' disparity and no other", "[lfa]") {
    // 3 x 2 grid, reference view 3: shard 2 of 2 holds views 4 and 5.
    lfa::Contents part = test::syntheticPartial(3, 2, 2, 2, {4, 5});
    part.viewDisparity = test::syntheticViewDisparity(part.metadata.grid, 3, {4, 5});
    const lfa::Reader reader = lfa::Reader::partialFromBytes(lfa::serialize(part), "part.lfp");
    REQUIRE(reader.hasViewDisparity());
    CHECK(reader.viewDisparity().packets.size() == 3);
    CHECK(reader.viewDisparityPacket(2) == part.viewDisparity->packets[2].bytes);

    lfa::Contents other = part;
    other.viewDisparity = test::syntheticViewDisparity(part.metadata.grid, 3, {1, 4});
    CHECK_THAT(errorOf([&] { lfa::serialize(other); }),
               Catch::Contains("view 1 is outside the 6 views, not one of this file's"));
    other.viewDisparity = test::syntheticViewDisparity(part.metadata.grid, 3, {4});
    CHECK_THAT(errorOf([&] { lfa::serialize(other); }),
               Catch::Contains("2 packets, the part's views and the reference need 3"));
}

} // namespace lf
