// The .lfa writer and reader: round trip, determinism, atomic writes, version rules.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Core/TestFiles.hpp"
#include "LfaFixtures.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <thread>

namespace lf {

using test::readBytes;

TEST_CASE("lfa round trip keeps metadata, index and packet bytes", "[lfa]") {
    const lfa::Contents contents = test::syntheticContents(3, 2);
    const lfa::Reader reader = lfa::Reader::fromBytes(lfa::serialize(contents));
    const lfa::Metadata& m = reader.metadata();
    CHECK(reader.majorVersion() == lfa::kMajorVersion);
    CHECK(m.grid.columns == 3);
    CHECK(m.grid.rows == 2);
    CHECK(m.grid.width == 16);
    CHECK(m.grid.height == 8);
    CHECK(m.grid.spacingX == 0.02);
    CHECK(m.grid.spacingY == 0.025);
    CHECK(m.grid.fovX == 0.7);
    CHECK(m.grid.d0 == 1.25);
    REQUIRE(m.grid.focusRange);
    CHECK(*m.grid.focusRange == FocusRange{-1.5f, 2.0f});
    CHECK(m.stream.referenceView == 3);
    CHECK(m.stream.codecPrivate == contents.metadata.stream.codecPrivate);
    CHECK(m.timeFrames == 1);
    CHECK(m.cookerVersion == "lightfield test");
    CHECK(m.cookerParameters == "codec=vp9 scheme=single-i");
    REQUIRE(reader.packetCount() == contents.packets.size());
    const std::vector<codec::PacketInfo> infos = reader.packetInfos();
    for (std::uint32_t i = 0; i < reader.packetCount(); ++i) {
        CHECK(reader.packet(i) == contents.packets[i].bytes);
        CHECK(infos[i].view == contents.packets[i].info.view);
        CHECK(infos[i].type == contents.packets[i].info.type);
        CHECK(infos[i].dependsOn == contents.packets[i].info.dependsOn);
        CHECK(infos[i].size == contents.packets[i].bytes.size());
    }
    CHECK(reader.fetcher()(2) == contents.packets[2].bytes);
    CHECK_FALSE(reader.hasFocusMaps());
}

TEST_CASE("lfa focus maps round trip per cell", "[lfa]") {
    const lfa::Contents contents = test::syntheticContents(3, 3, true);
    const lfa::Reader reader = lfa::Reader::fromBytes(lfa::serialize(contents));
    REQUIRE(reader.hasFocusMaps());
    CHECK(reader.focusMapWidth() == 4);
    CHECK(reader.focusMapHeight() == 2);
    for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) {
            CHECK(reader.focusMap(c, r).data == contents.focusMaps->maps[std::size_t(r * 2 + c)].data);
        }
    }
    CHECK_THROWS_WITH(reader.focusMap(2, 0), Catch::Contains("cell 2,0 is outside the 2 x 2 cells"));
}

TEST_CASE("lfa writer is deterministic and writes atomically", "[lfa]") {
    const std::filesystem::path folder = test::freshFolder("lfa-determinism");
    const lfa::Contents contents = test::syntheticContents(4, 3, true);
    lfa::writeFile(folder / "a.lfa", contents);
    lfa::writeFile(folder / "b.lfa", contents);
    const auto a = readBytes(folder / "a.lfa");
    CHECK(a == readBytes(folder / "b.lfa"));
    CHECK(a == lfa::serialize(contents));
    // Overwriting replaces the file whole and leaves no temporary behind.
    lfa::writeFile(folder / "a.lfa", test::syntheticContents(2, 2));
    CHECK(lfa::Reader::open(folder / "a.lfa").packetCount() == 4);
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) {
        ++files;
    }
    CHECK(files == 2);
    CHECK(lfa::looksLikeLfa(folder / "a.lfa"));
    CHECK_FALSE(lfa::looksLikeLfa(folder));
}

TEST_CASE("lfa reader opens files and names missing ones", "[lfa]") {
    const std::filesystem::path folder = test::freshFolder("lfa-open");
    lfa::writeFile(folder / "grid.lfa", test::syntheticContents());
    const lfa::Reader reader = lfa::Reader::open(folder / "grid.lfa");
    CHECK(reader.packet(1) == test::syntheticContents().packets[1].bytes);
    CHECK_THROWS_WITH(lfa::Reader::open(folder / "missing.lfa"), Catch::Contains("does not exist"));
    CHECK_THROWS_WITH(lfa::Reader::open(folder), Catch::Contains("not a regular file"));
}

TEST_CASE("lfa reader serves packets to several threads at once", "[lfa]") {
    const std::filesystem::path folder = test::freshFolder("lfa-threads");
    const lfa::Contents contents = test::syntheticContents(4, 4);
    lfa::writeFile(folder / "grid.lfa", contents);
    const codec::PacketFetcher fetch =
        lfa::Reader::open(folder / "grid.lfa").fetcher(); // outlives the reader
    std::atomic<int> wrong{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            for (std::uint32_t i = 0; i < 200; ++i) {
                const std::uint32_t index =
                    (i * 7 + std::uint32_t(t)) % std::uint32_t(contents.packets.size());
                wrong += fetch(index) == contents.packets[index].bytes ? 0 : 1;
            }
        });
    }
    for (std::thread& thread : threads) {
        thread.join();
    }
    CHECK(wrong == 0);
}

TEST_CASE("lfa reader reads a newer minor version and skips its added fields", "[lfa]") {
    constexpr std::uint32_t kExtra = 32; // a longer header
    test::Tamper tamper;
    tamper.metadata = [](std::vector<std::uint8_t>& m) {
        m.insert(m.end(), {9, 9, 9, 9});
    };
    tamper.header = [&](lfa::Header& h) {
        h.minor = lfa::kMinorVersion + 1;
        h.headerSize += kExtra;
        h.metadataOffset += kExtra;
        h.indexOffset += kExtra;
        h.packetsOffset += kExtra;
        h.fileSize += kExtra;
    };
    const lfa::Contents contents = test::syntheticContents();
    const lfa::Reader reader = lfa::Reader::fromBytes(test::buildFile(contents, tamper));
    CHECK(reader.minorVersion() == lfa::kMinorVersion + 1);
    CHECK(reader.metadata().cookerParameters == contents.metadata.cookerParameters);
    CHECK(reader.packet(0) == contents.packets[0].bytes);

    // The same trailing metadata in a file of the reader's own version is an error.
    test::Tamper sameVersion;
    sameVersion.metadata = tamper.metadata;
    CHECK_THROWS_WITH(lfa::Reader::fromBytes(test::buildFile(contents, sameVersion)),
                      Catch::Contains("4 unexpected bytes after the last field"));
}

TEST_CASE("lfa writer refuses inconsistent contents", "[lfa]") {
    lfa::Contents contents = test::syntheticContents();
    contents.metadata.stream.width = 32;
    CHECK_THROWS_WITH(lfa::serialize(contents), Catch::Contains("the stream is 32 x 8 px, the views 16 x 8"));
    contents = test::syntheticContents();
    contents.packets.pop_back();
    CHECK_THROWS_WITH(lfa::serialize(contents), Catch::Contains("index has 5 packets"));
    contents = test::syntheticContents(3, 3, true);
    contents.focusMaps->maps.pop_back();
    CHECK_THROWS_WITH(lfa::serialize(contents), Catch::Contains("3 maps given"));
}

} // namespace lf
