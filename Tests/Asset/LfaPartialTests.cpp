// Version 1.1 of the .lfa format: coded focus maps, partial cooks (their own magic, a shard section, an index
// of the shard's views only), and 1.0 files still read. Corruptions of the new sections are refused by name.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaSections.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Core/Error.hpp"
#include "LfaFixtures.hpp"

#include <catch2/catch.hpp>

namespace lf {
namespace {

std::string openError(const std::vector<std::uint8_t>& bytes, bool partial) {
    try {
        if (partial) {
            lfa::Reader::partialFromBytes(bytes, "bad.lfp");
        } else {
            lfa::Reader::fromBytes(bytes, "bad.lfa");
        }
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

// 3 x 2 grid (reference view 3, 2 cells): shard 2 of 2 holds views 4 and 5 and cell 1.
lfa::Contents partTwo() {
    return test::syntheticPartial(3, 2, 2, 2, {4, 5}, {1}, true);
}

} // namespace

TEST_CASE("lfa 1.1: coded focus maps round trip packet by packet", "[lfa]") {
    lfa::Contents contents = test::syntheticContents(3, 3);
    contents.codedMaps = test::syntheticCodedMaps(contents.metadata.grid);
    const lfa::Reader reader = lfa::Reader::fromBytes(lfa::serialize(contents));
    CHECK(reader.minorVersion() == 1);
    REQUIRE(reader.hasCodedFocusMaps());
    CHECK(reader.hasFocusMaps());
    CHECK(reader.focusMapWidth() == 4);
    CHECK(reader.focusMapHeight() == 2);
    const lfa::CodedFocusMaps& maps = reader.codedFocusMaps();
    CHECK(maps.codeMin == -1.5f);
    CHECK(maps.codeMax == 2.0f);
    CHECK(maps.stream.range == codec::YuvRange::Full);
    CHECK(maps.stream.scheme == codec::Scheme::SingleI);
    REQUIRE(maps.packets.size() == 4);
    for (std::uint32_t i = 0; i < 4; ++i) {
        CHECK(reader.codedMapPacket(i) == contents.codedMaps->packets[i].bytes);
        CHECK(maps.packets[i].info.view == i);
        CHECK(maps.packets[i].info.dependsOn == (i == 0 ? -1 : 0));
        CHECK(reader.codedMapPacketOfCell(i) == std::int32_t(i));
    }
    CHECK_THROWS_WITH(reader.focusMap(0, 0), Catch::Contains("coded as video"));
}

TEST_CASE("lfa 1.1: codes quantise the focus range to 8 bits and back", "[lfa]") {
    lfa::CodedFocusMaps maps = test::syntheticCodedMaps(test::syntheticContents(3, 3).metadata.grid);
    ImageF map(4, 2, 1);
    map.data = {-1.5f, 2.0f, 0.25f, -9.0f, 9.0f, 1.0f, 0.0f, -0.5f};
    const codec::YuvFrame frame = lfa::quantiseMap(map, maps);
    CHECK(frame.planes8[0][0] == 0);
    CHECK(frame.planes8[0][1] == 255);
    CHECK(frame.planes8[0][3] == 0);   // clamped
    CHECK(frame.planes8[0][4] == 255); // clamped
    CHECK(frame.planes8[1].size() == 2);
    CHECK(frame.planes8[1][0] == 128);
    const ImageF back = lfa::dequantiseMap(frame, maps, "map");
    const float step = 3.5f / 255.0f;
    for (std::size_t i : {0u, 1u, 2u, 5u, 6u, 7u}) {
        CHECK(back.data[i] == Approx(map.data[i]).margin(step / 2 + 1e-6f));
    }
    maps.stream.width = 5;
    CHECK_THROWS_WITH(lfa::quantiseMap(map, maps), Catch::Contains("the stream 5 x 2"));
}

TEST_CASE("lfa 1.1: a partial cook has its own magic and holds its shard's views", "[lfa]") {
    const lfa::Contents contents = partTwo();
    const std::vector<std::uint8_t> bytes = lfa::serialize(contents);
    CHECK(std::equal(lfa::kPartialMagic.begin(), lfa::kPartialMagic.end(), bytes.begin()));
    const lfa::Reader reader = lfa::Reader::partialFromBytes(bytes, "two.lfp");
    REQUIRE(reader.isPartial());
    CHECK(reader.shard().index == 2);
    CHECK(reader.shard().count == 2);
    CHECK(reader.shard().referenceHash == 0x1234);
    CHECK(reader.shard().views == std::vector<lfa::ShardInfo::View>{{4, 0x1004}, {5, 0x1005}});
    CHECK(reader.shard().cells == std::vector<std::uint32_t>{1});
    REQUIRE(reader.packetCount() == 3);
    CHECK(reader.packetInfos()[0].view == 3);
    CHECK(reader.codedMapPacketOfCell(0) == 0); // the reference cell, every part's intra frame
    CHECK(reader.codedMapPacketOfCell(1) == 1);
    // Each kind of reader refuses the other kind by name.
    CHECK_THAT(openError(bytes, false),
               Catch::Contains("bad.lfa: is a partial cook") && Catch::Contains("lightfield cook --merge"));
    CHECK_THAT(openError(lfa::serialize(test::syntheticContents()), true),
               Catch::Contains("bad.lfp: is an .lfa asset, not a partial cook"));
    CHECK_THROWS_WITH(lfa::Reader::fromBytes(lfa::serialize(test::syntheticContents())).shard(),
                      Catch::Contains("is an asset, not a partial cook"));
}

TEST_CASE("lfa 1.0 files still read, float32 maps included", "[lfa]") {
    const lfa::Contents contents = test::syntheticContents(3, 3, true);
    test::Tamper version10;
    version10.header = [](lfa::Header& h) {
        test::olderHeader(h, 0, lfa::kHeaderSizeV1_0);
    };
    const lfa::Reader reader = lfa::Reader::fromBytes(test::buildFile(contents, version10));
    CHECK(reader.minorVersion() == 0);
    CHECK(reader.packet(1) == contents.packets[1].bytes);
    CHECK(reader.focusMap(1, 1).data == contents.focusMaps->maps[3].data);
    // 1.0 knew no coded maps or shards: those flags are errors there.
    test::Tamper flagged = version10;
    flagged.header = [&](lfa::Header& h) {
        version10.header(h);
        h.flags |= lfa::kFlagCodedFocusMaps;
    };
    CHECK_THAT(openError(test::buildFile(contents, flagged), false),
               Catch::Contains("unknown header flags 0x3 for an asset of version 1.0"));
}

TEST_CASE("lfa 1.1: corrupt shard sections are refused by name", "[lfa][corrupt]") {
    const std::vector<std::uint8_t> good = lfa::serialize(partTwo());
    const lfa::Header header = lfa::decodeHeader(good, good.size(), "x", lfa::FileKind::Partial);
    const lfa::Metadata metadata = partTwo().metadata;
    // Re-encode the section after an edit, fixing its CRC, so the check behind the CRC answers.
    auto withShard = [&](const std::function<void(lfa::ShardInfo&)>& edit) {
        lfa::ShardInfo shard = *partTwo().shard;
        edit(shard);
        const std::vector<std::uint8_t> section = lfa::encodeShardSection(shard);
        return std::string([&] {
            try {
                lfa::decodeShardSection(section, metadata.grid, metadata.stream.referenceView, "bad.lfp");
            } catch (const Error& error) {
                return std::string(error.what());
            }
            return std::string("no error");
        }());
    };
    CHECK_THAT(withShard([](auto& s) { s.index = 3; }), Catch::Contains("shard 3 of 2 is not 1 <= K <= N"));
    CHECK_THAT(withShard([](auto& s) { s.count = 0; }), Catch::Contains("of 0 is not 1 <= K <= N"));
    CHECK_THAT(withShard([](auto& s) { s.views[0].view = 3; }),
               Catch::Contains("view 3 (entry 0) is not an ascending view") &&
                   Catch::Contains("reference 3"));
    CHECK_THAT(withShard([](auto& s) { std::swap(s.views[0], s.views[1]); }),
               Catch::Contains("view 4 (entry 1) is not an ascending view"));
    CHECK_THAT(withShard([](auto& s) { s.views.push_back({9, 0}); }), Catch::Contains("view 9 (entry 2)"));
    CHECK_THAT(withShard([](auto& s) { s.cells = {2}; }),
               Catch::Contains("cell 2 (entry 0) is not an ascending cell"));
    CHECK_THAT(withShard([](auto& s) { s.views.resize(6); }),
               Catch::Contains("6 views and 1 cells do not fit"));

    std::vector<std::uint8_t> flipped = good;
    flipped[header.shardOffset + 9] ^= 0x01;
    CHECK_THAT(openError(flipped, true), Catch::Contains("bad.lfp: shard section: checksum mismatch"));

    // The index must hold exactly the views the section lists.
    lfa::Contents missing = partTwo();
    missing.packets.pop_back();
    CHECK_THROWS_WITH(lfa::serialize(missing),
                      Catch::Contains("index has 2 packets, the part's shard section lists 3 views"));
    lfa::Contents other = partTwo();
    other.packets[2] = test::syntheticContents(3, 2).packets[1]; // view 0 in place of view 5
    CHECK_THROWS_WITH(lfa::serialize(other),
                      Catch::Contains("view 0 is not one the part's shard section lists"));
    // Maps of cells the part does not list.
    lfa::Contents cells = partTwo();
    cells.shard->cells.clear();
    CHECK_THROWS_WITH(lfa::serialize(cells),
                      Catch::Contains("2 packets, the part's cells and the reference need 1"));
}

TEST_CASE("lfa 1.1: corrupt coded focus-map sections are refused by name", "[lfa][corrupt]") {
    lfa::Contents contents = test::syntheticContents(3, 3);
    contents.codedMaps = test::syntheticCodedMaps(contents.metadata.grid);
    const std::vector<std::uint8_t> good = lfa::serialize(contents);
    const lfa::Header header = lfa::decodeHeader(good, good.size(), "x");
    const GridMetadata& grid = contents.metadata.grid;
    auto decodeError = [&](const lfa::CodedFocusMaps& maps) {
        const std::vector<std::uint8_t> section = lfa::encodeCodedMaps(maps, grid);
        try {
            lfa::decodeCodedMaps(section, section.size(), grid, nullptr, "bad.lfa");
        } catch (const Error& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    // A valid section with one u32 field changed and the table CRC fixed (so the check behind it answers).
    auto patchedError = [&](std::size_t offset, std::uint32_t value) {
        std::vector<std::uint8_t> section = lfa::encodeCodedMaps(*contents.codedMaps, grid);
        test::putU32(section, offset, value);
        const std::size_t tableEnd = lfa::kCodedMapHeaderSize + 4 +
                                     contents.codedMaps->stream.codecPrivate.size() +
                                     contents.codedMaps->packets.size() * lfa::kCodedMapEntrySize;
        std::vector<std::uint8_t> zeroed(section.begin(), section.begin() + std::ptrdiff_t(tableEnd));
        test::putU32(zeroed, 36, 0);
        test::putU32(section, 36, lfa::crc32(zeroed));
        try {
            lfa::decodeCodedMaps(section, section.size(), grid, nullptr, "bad.lfa");
        } catch (const Error& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    lfa::CodedFocusMaps maps = *contents.codedMaps;
    SECTION("fields behind the table CRC") {
        CHECK_THAT(patchedError(8, 17),
                   Catch::Contains("map size 17 x 2 must be within the view size 16 x 8"));
        CHECK_THAT(patchedError(28, 7), Catch::Contains("reference cell 7 is outside the 4 cells"));
        CHECK_THAT(patchedError(0, 3), Catch::Contains("3 x 2 cells do not match the 3 x 3 grid"));
        CHECK_THAT(patchedError(24, 9), Catch::Contains("codec has the unknown value 9"));
        maps.stream.width = 3;
        CHECK_THAT(decodeError(maps), Catch::Contains("is odd, which 4:2:0 maps never are"));
        maps = *contents.codedMaps;
        std::swap(maps.packets[1], maps.packets[2]);
        CHECK_THAT(decodeError(maps), Catch::Contains("out of ascending order"));
        maps = *contents.codedMaps;
        maps.packets[2].info.view = 1;
        CHECK_THAT(decodeError(maps), Catch::Contains("has a second packet"));
        maps = *contents.codedMaps;
        maps.packets.pop_back();
        CHECK_THAT(decodeError(maps), Catch::Contains("3 packets, the 4 cells need 4"));
        maps = *contents.codedMaps;
        maps.packets[1].info.type = codec::FrameType::Intra;
        CHECK_THAT(decodeError(maps), Catch::Contains("entry 1: frame type 1"));
    }
    SECTION("the writer refuses what the reader would") {
        maps.codeMax = maps.codeMin;
        CHECK_THROWS_WITH(lfa::encodeCodedMaps(maps, grid), Catch::Contains("is not a finite MIN < MAX"));
        maps = *contents.codedMaps;
        std::swap(maps.packets[0], maps.packets[1]);
        CHECK_THROWS_WITH(lfa::encodeCodedMaps(maps, grid), Catch::Contains("reference cell's intra frame"));
    }
    SECTION("checksums: table and packets") {
        std::vector<std::uint8_t> table = good;
        table[header.codedMapsOffset + 17] ^= 0x40; // inside code min
        CHECK_THAT(openError(table, false),
                   Catch::Contains("coded focus-map section: table checksum mismatch"));
        std::vector<std::uint8_t> packet = good;
        packet[good.size() - 3] ^= 0x40; // inside the last map packet
        const lfa::Reader reader = lfa::Reader::fromBytes(packet, "bad.lfa");
        CHECK_THROWS_WITH(reader.codedMapPacket(3),
                          Catch::Contains("focus-map packet 3 (cell 3) checksum mismatch"));
        CHECK(reader.codedMapPacket(2) == contents.codedMaps->packets[2].bytes);
    }
    SECTION("flag and size disagree, and only one kind of maps") {
        test::Tamper noFlag;
        lfa::Contents both = test::syntheticContents(3, 3, true);
        both.codedMaps = contents.codedMaps;
        CHECK_THROWS_WITH(lfa::serialize(both),
                          Catch::Contains("holds both a float32 and a coded focus-map section"));
        std::vector<std::uint8_t> cleared = good;
        lfa::Header h = header;
        h.flags = 0;
        const std::vector<std::uint8_t> encoded = lfa::encodeHeader(h);
        std::copy(encoded.begin(), encoded.end(), cleared.begin());
        CHECK_THAT(openError(cleared, false),
                   Catch::Contains("the coded focus-map section flag and the coded focus-map section size"));
    }
}

TEST_CASE("lfa 1.1: every truncation and single-byte flip of a partial with maps is refused",
          "[lfa][corrupt]") {
    const std::vector<std::uint8_t> file = lfa::serialize(partTwo());
    const test::Refusals refused = test::refusedCorruptions(
        file,
        [](std::vector<std::uint8_t> bytes) {
            const lfa::Reader reader = lfa::Reader::partialFromBytes(std::move(bytes));
            for (std::uint32_t p = 0; p < reader.packetCount(); ++p) {
                reader.packet(p);
            }
            for (std::uint32_t p = 0; p < reader.codedFocusMaps().packets.size(); ++p) {
                reader.codedMapPacket(p);
            }
        },
        3);
    CHECK(refused.truncations == (file.size() + 2) / 3);
    // Every byte is under a checksum: header, metadata, index, packets, shard section, map table and packets.
    CHECK(refused.flips == file.size());
}

} // namespace lf
