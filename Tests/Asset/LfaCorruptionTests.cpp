// Hand-made corruptions of .lfa files: each must give an lf::Error whose message names the problem,
// never a crash or a packet handed to a decoder unverified.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Core/Error.hpp"
#include "LfaFixtures.hpp"

#include <catch2/catch.hpp>

namespace lf {
namespace {

using test::buildFile;
using test::Tamper;

// Metadata byte offsets (docs/asset-format.md, "Metadata").
constexpr std::size_t kColumnsOffset = 0;
constexpr std::size_t kWidthOffset = 8;

std::string openError(const std::vector<std::uint8_t>& bytes) {
    try {
        lfa::Reader::fromBytes(bytes, "bad.lfa");
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("lfa: bad magic", "[lfa][corrupt]") {
    std::vector<std::uint8_t> file = lfa::serialize(test::syntheticContents());
    file[1] = 'X';
    CHECK_THAT(openError(file), Catch::Contains("bad.lfa: not an .lfa file: bad magic bytes"));
    CHECK_THAT(openError({1, 2, 3}), Catch::Contains("not an .lfa file: it is 3 bytes"));
}

TEST_CASE("lfa: newer major version is refused", "[lfa][corrupt]") {
    Tamper tamper;
    tamper.header = [](lfa::Header& h) {
        h.major = lfa::kMajorVersion + 1;
    };
    CHECK_THAT(openError(buildFile(test::syntheticContents(), tamper)),
               Catch::Contains("format version 2.2 is newer than this reader (1.2)") &&
                   Catch::Contains("update lightfield or re-cook"));
}

TEST_CASE("lfa: header checksum", "[lfa][corrupt]") {
    std::vector<std::uint8_t> file = lfa::serialize(test::syntheticContents());
    file[40] ^= 0x01; // metadata size
    CHECK_THAT(openError(file), Catch::Contains("header checksum mismatch"));
}

TEST_CASE("lfa: truncated index", "[lfa][corrupt]") {
    const lfa::Contents contents = test::syntheticContents();
    const std::vector<std::uint8_t> whole = lfa::serialize(contents);
    const lfa::Header header = lfa::decodeHeader(whole, whole.size(), "x");
    SECTION("file cut inside the index") {
        std::vector<std::uint8_t> file(whole.begin(), whole.begin() + std::ptrdiff_t(header.indexOffset + 5));
        CHECK_THAT(openError(file), Catch::Contains("truncated: the header says the file is"));
    }
    SECTION("compressed index shorter than its stream") {
        Tamper tamper;
        tamper.index = [](std::vector<std::uint8_t>& index) {
            index.resize(index.size() / 2);
        };
        CHECK_THAT(openError(buildFile(contents, tamper)),
                   Catch::Contains("index: the compressed data is truncated"));
    }
    SECTION("index inflates to fewer entries than the header counts") {
        Tamper tamper;
        tamper.entries = [](std::vector<lfa::PacketEntry>& e) {
            e.pop_back();
        };
        tamper.header = [](lfa::Header& h) {
            h.packetCount += 1;
            h.indexUncompressedSize += lfa::kIndexEntrySize;
        };
        CHECK_THAT(openError(buildFile(contents, tamper)),
                   Catch::Contains("bad.lfa: index: inflates to 160 bytes"));
    }
}

TEST_CASE("lfa: packet outside the file", "[lfa][corrupt]") {
    Tamper tamper;
    tamper.entries = [](std::vector<lfa::PacketEntry>& e) {
        e[2].offset = 1u << 30;
    };
    CHECK_THAT(openError(buildFile(test::syntheticContents(), tamper)),
               Catch::Contains("index entry 2: packet (offset 1073741824, 23 bytes) lies outside the packet "
                               "section"));
    Tamper tooLong;
    tooLong.entries = [](std::vector<lfa::PacketEntry>& e) {
        e.back().size += 1;
    };
    CHECK_THAT(openError(buildFile(test::syntheticContents(), tooLong)), Catch::Contains("lies outside"));
    Tamper section;
    section.header = [](lfa::Header& h) {
        h.packetsSize += 100;
    };
    CHECK_THAT(openError(buildFile(test::syntheticContents(), section)),
               Catch::Contains("packet section (offset") && Catch::Contains("lies outside the file"));
}

TEST_CASE("lfa: checksum mismatch", "[lfa][corrupt]") {
    const lfa::Contents contents = test::syntheticContents(3, 3, true);
    std::vector<std::uint8_t> file = lfa::serialize(contents);
    const lfa::Header header = lfa::decodeHeader(file, file.size(), "x");
    SECTION("packet: opening works, fetching the packet fails before any decoder sees it") {
        file[header.packetsOffset + 3] ^= 0xff; // inside packet 0
        const lfa::Reader reader = lfa::Reader::fromBytes(file, "bad.lfa");
        CHECK_THROWS_WITH(reader.packet(0), Catch::Contains("bad.lfa: packet 0 (view 4) checksum mismatch"));
        CHECK_THROWS_WITH(reader.fetcher()(0), Catch::Contains("checksum mismatch"));
        CHECK(reader.packet(1) == contents.packets[1].bytes);
    }
    SECTION("metadata") {
        file[header.metadataOffset + 2] ^= 0x10;
        CHECK_THAT(openError(file), Catch::Contains("bad.lfa: metadata checksum mismatch"));
    }
    SECTION("index") {
        file[header.indexOffset + 3] ^= 0x10;
        CHECK_THAT(openError(file), Catch::Contains("bad.lfa: index checksum mismatch"));
    }
    SECTION("focus map") {
        file[file.size() - 2] ^= 0x10;
        const lfa::Reader reader = lfa::Reader::fromBytes(file, "bad.lfa");
        CHECK_THROWS_WITH(reader.focusMap(1, 1), Catch::Contains("focus map of cell 1,1: checksum mismatch"));
    }
}

TEST_CASE("lfa: absurd dimensions or grid", "[lfa][corrupt]") {
    const lfa::Contents contents = test::syntheticContents();
    Tamper width;
    width.metadata = [](std::vector<std::uint8_t>& m) {
        test::putU32(m, kWidthOffset, 1u << 30);
    };
    CHECK_THAT(openError(buildFile(contents, width)),
               Catch::Contains("bad.lfa: metadata: view width 1073741824 is outside 1..16384"));
    Tamper grid;
    grid.metadata = [](std::vector<std::uint8_t>& m) {
        test::putU32(m, kColumnsOffset, 100000);
    };
    CHECK_THAT(openError(buildFile(contents, grid)),
               Catch::Contains("metadata: columns 100000 is outside 2..64"));
    Tamper packets;
    packets.header = [](lfa::Header& h) {
        h.packetCount = 0xffffffffu;
    };
    CHECK_THAT(openError(buildFile(contents, packets)),
               Catch::Contains("packet count 4294967295 is outside"));
    Tamper blob;
    blob.metadata = [](std::vector<std::uint8_t>& m) {
        test::putU32(m, 76, 0x7fffffffu);
    };
    CHECK_THAT(openError(buildFile(contents, blob)),
               Catch::Contains("field 'codec private data' is 2147483647 bytes, more than the limit"));
}

TEST_CASE("lfa: inconsistent index entries", "[lfa][corrupt]") {
    const lfa::Contents contents = test::syntheticContents();
    auto withEntries = [&](std::function<void(std::vector<lfa::PacketEntry>&)> edit) {
        Tamper tamper;
        tamper.entries = std::move(edit);
        return openError(buildFile(contents, tamper));
    };
    CHECK_THAT(withEntries([](auto& e) { e[1].info.dependsOn = 1; }),
               Catch::Contains("index entry 1: depends on 1, which is not an earlier packet"));
    CHECK_THAT(withEntries([](auto& e) { e[0].info.dependsOn = 0; }),
               Catch::Contains("an intra packet depends on none"));
    CHECK_THAT(withEntries([](auto& e) { e[1].info.view = 99; }),
               Catch::Contains("view 99 is outside the grid"));
    CHECK_THAT(withEntries([](auto& e) { e[2].info.view = e[1].info.view; }),
               Catch::Contains("has a second packet"));
    CHECK_THAT(withEntries([](auto& e) { e[1].info.time = 1; }), Catch::Contains("time 1 is outside"));
    CHECK_THAT(withEntries([](auto& e) { e[1].info.type = codec::FrameType(7); }),
               Catch::Contains("frame type 7 is unknown"));
}

TEST_CASE("lfa: every truncation and every single-byte flip is refused with an lf::Error", "[lfa][corrupt]") {
    const std::vector<std::uint8_t> file = lfa::serialize(test::syntheticContents(2, 2, true));
    const test::Refusals refused = test::refusedCorruptions(file, [](std::vector<std::uint8_t> bytes) {
        const lfa::Reader reader = lfa::Reader::fromBytes(std::move(bytes));
        for (std::uint32_t p = 0; p < reader.packetCount(); ++p) {
            reader.packet(p);
        }
        reader.focusMap(0, 0);
    });
    CHECK(refused.truncations == file.size());
    // Every byte of the file is covered by a checksum (header, metadata, index, packets, map table, maps).
    CHECK(refused.flips == file.size());
}

} // namespace lf
