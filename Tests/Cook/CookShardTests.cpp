// Sharded cooks (docs/asset-format.md, "Partial cooks"): the split, hermetic shards that read only their own
// views, merged files byte-identical to an unsharded cook whatever the shard count, and merges of parts that
// do not belong together refused by name with nothing written.
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Cook/CookMerge.hpp"
#include "Cook/CookShard.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Core/TestFiles.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

namespace lf {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> cookShards(const fs::path& input, const fs::path& folder, int count,
                                 const cook::CookSettings& settings) {
    std::vector<fs::path> parts;
    for (int index = 1; index <= count; ++index) {
        parts.push_back(folder / ("part-" + std::to_string(index) + "-of-" + std::to_string(count) + ".lfp"));
        cook::cookFolder(input, parts.back(), settings, {}, {}, cook::Shard{index, count});
    }
    return parts;
}

std::string mergeError(const std::vector<fs::path>& parts, const fs::path& output) {
    try {
        cook::mergeFiles(parts, output);
    } catch (const Error& error) {
        return error.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("shards split the views other than the reference, and the cells, into even runs", "[cook][shard]") {
    const GridMetadata grid = test::smallGrid(4, 3, 8, 8); // 12 views, reference 6, 6 cells
    std::set<std::uint32_t> views, cells;
    for (int index = 1; index <= 5; ++index) {
        const cook::ShardWork work = cook::shardWork(grid, 6, true, {index, 5});
        CHECK((work.views.size() == 2 || work.views.size() == 3));
        CHECK(work.cells.size() <= 2);
        for (const std::uint32_t view : work.views) {
            CHECK(view != 6);
            CHECK(views.insert(view).second);
        }
        cells.insert(work.cells.begin(), work.cells.end());
    }
    CHECK(views.size() == 11);
    CHECK(cells.size() == 6);
    CHECK(cook::shardWork(grid, 6, false, {2, 5}).cells.empty());
    CHECK(cook::shardWork(grid, 6, true, {1, 20}).views.empty()); // more shards than views: empty runs
    // What a shard reads: the reference, its views, its cells' corners and the reference cell's.
    const cook::ShardWork work = cook::shardWork(grid, 6, true, {1, 5});
    const std::vector<bool> read = cook::viewsRead(grid, 6, true, work);
    CHECK(read[6]);
    for (const std::uint32_t view : work.views) {
        CHECK(read[view]);
    }
    CHECK(cook::parseShard("2/4") == cook::Shard{2, 4});
    CHECK_THROWS_WITH(cook::parseShard("5/4"), Catch::Contains("needs 1 <= K <= N"));
    CHECK_THROWS_WITH(cook::parseShard("0/4"), Catch::Contains("needs 1 <= K <= N"));
    CHECK_THROWS_WITH(cook::parseShard("2-4"), Catch::Contains("is not K/N"));
    CHECK_THROWS_WITH(cook::parseShard("2/x"), Catch::Contains("is not K/N"));
}

TEST_CASE("a 16 x 16 grid cooked in 1, 2 and 4 shards merges to the unsharded file's bytes and pixels",
          "[cook][shard]") {
    const fs::path root = test::freshFolder("cook-shards");
    const LightField original =
        makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(16, 16, 32, 32));
    writeLightFieldFolder(root / "views", original);
    cook::CookSettings settings; // the defaults, VP9 single-I, at a fixed quality (the search's shards are
    settings.maxLossDb.reset();  // QualitySearchTests')
    cook::cookFolder(root / "views", root / "whole.lfa", settings);
    const std::vector<std::uint8_t> whole = test::readBytes(root / "whole.lfa");
    const LightField expected = cook::decodeLightField(lfa::Reader::open(root / "whole.lfa"));
    for (const int count : {1, 2, 4}) {
        INFO(count << " shards");
        const fs::path folder = root / std::to_string(count);
        fs::create_directories(folder);
        const std::vector<fs::path> parts = cookShards(root / "views", folder, count, settings);
        // Any order of the parts gives the same file.
        const std::vector<fs::path> reversed(parts.rbegin(), parts.rend());
        cook::mergeFiles(reversed, folder / "merged.lfa");
        CHECK(test::readBytes(folder / "merged.lfa") == whole);
        const LightField decoded = cook::decodeLightField(lfa::Reader::open(folder / "merged.lfa"));
        REQUIRE(decoded.views.size() == 256);
        for (std::size_t view = 0; view < decoded.views.size(); ++view) {
            REQUIRE(decoded.views[view].rgba == expected.views[view].rgba);
        }
        CHECK(test::temporaryFileCount(folder) == 0);
    }
    // A partial cooked again is the same bytes.
    const fs::path again = root / "again.lfp";
    cook::cookFolder(root / "views", again, settings, {}, {}, cook::Shard{3, 4});
    CHECK(test::readBytes(again) == test::readBytes(root / "4" / "part-3-of-4.lfp"));
}

TEST_CASE("a shard reads only its own views, so it cooks from a folder holding just those", "[cook][shard]") {
    const fs::path root = test::freshFolder("cook-shard-hermetic");
    const LightField original = makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(5, 4, 32, 32));
    writeLightFieldFolder(root / "views", original);
    cook::CookSettings settings;
    settings.maxLossDb.reset(); // fixed: with --quality auto every shard also reads the search's sample
    settings.focusMaps = true;
    settings.focusMapDivisor = 2;
    cook::cookFolder(root / "views", root / "whole.lfa", settings);
    const std::vector<fs::path> parts = cookShards(root / "views", root, 3, settings);
    cook::mergeFiles(parts, root / "merged.lfa");
    CHECK(test::readBytes(root / "merged.lfa") == test::readBytes(root / "whole.lfa"));

    // Shard 2 again, from a folder with only the files it said it read: the same partial.
    const cook::CookResult read =
        cook::cookFolder(root / "views", root / "listed.lfp", settings, {}, {}, cook::Shard{2, 3});
    CHECK(read.inputs.size() < original.views.size() + 1);
    fs::create_directories(root / "sandbox");
    for (const fs::path& file : read.inputs) {
        fs::copy_file(file, root / "sandbox" / file.filename());
    }
    cook::cookFolder(root / "sandbox", root / "sandboxed.lfp", settings, {}, {}, cook::Shard{2, 3});
    CHECK(test::readBytes(root / "sandboxed.lfp") == test::readBytes(parts[1]));
    // A view it needs is missing: named.
    fs::remove(root / "sandbox" / read.inputs.back().filename());
    CHECK_THROWS_WITH(cook::cookFolder(root / "sandbox", root / "x.lfp", settings, {}, {}, cook::Shard{2, 3}),
                      Catch::Contains("is missing: expected file") &&
                          Catch::Contains(read.inputs.back().filename().string()));
}

TEST_CASE("a folder without a sidecar shards by the grid its file names tell (Stanford's out_RR_CC_*)",
          "[cook][shard]") {
    const fs::path root = test::freshFolder("cook-shard-names");
    writeLightFieldFolder(root / "written",
                          makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(5, 4, 32, 32)));
    fs::create_directories(root / "views");
    fs::create_directories(root / "hci");
    for (int row = 0; row < 4; ++row) {
        for (int column = 0; column < 5; ++column) {
            const fs::path written =
                root / "written" / (std::to_string(row) + "_" + std::to_string(column) + ".png");
            char stanford[48];
            std::snprintf(stanford, sizeof stanford, "out_%02d_%02d_-12.5_40.0.png", row, column);
            fs::copy_file(written, root / "views" / stanford);
            if (column < 4) { // a square 4 x 4, so the count alone tells an unsharded read the size
                fs::copy_file(written,
                              root / "hci" / ("input_Cam" + std::to_string(row * 4 + column) + ".png"));
            }
        }
    }
    cook::CookSettings settings;
    settings.maxLossDb.reset(); // fixed: QualityChoiceTests covers the sample's read
    cook::cookFolder(root / "views", root / "whole.lfa", settings);
    CHECK(lfa::Reader::open(root / "whole.lfa").metadata().grid.columns == 5);
    for (const int count : {2, 3}) {
        INFO(count << " shards");
        const fs::path folder = root / std::to_string(count);
        fs::create_directories(folder);
        cook::mergeFiles(cookShards(root / "views", folder, count, settings), folder / "merged.lfa");
        CHECK(test::readBytes(folder / "merged.lfa") == test::readBytes(root / "whole.lfa"));
    }
    // The listing tells the size, so it is one of the shard's inputs (a build re-cooks when it changes).
    const cook::CookResult shard =
        cook::cookFolder(root / "views", root / "x.lfp", settings, {}, {}, cook::Shard{1, 2});
    CHECK(std::find(shard.inputs.begin(), shard.inputs.end(), root / "views") != shard.inputs.end());
    // Camera numbers (row * columns + column) cannot tell the columns to a read of some views (the count of
    // the files present is not the grid's): refused, saying what is needed.
    CHECK_NOTHROW(cook::cookFolder(root / "hci", root / "hci.lfa", settings));
    CHECK_THROWS_WITH(cook::cookFolder(root / "hci", root / "y.lfp", settings, {}, {}, cook::Shard{1, 2}),
                      Catch::Contains("input_CamNNN") && Catch::Contains("lightfield.json") &&
                          Catch::Contains("do not tell the number of columns"));
    CHECK_FALSE(fs::exists(root / "y.lfp"));
}

TEST_CASE("merging parts that do not belong together is refused, naming the part, and writes nothing",
          "[cook][shard]") {
    const fs::path root = test::freshFolder("cook-merge-refusals");
    const LightField original = makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(4, 4, 32, 32));
    writeLightFieldFolder(root / "views", original);
    cook::CookSettings settings;
    settings.maxLossDb.reset(); // fixed, so each refusal below is the one named (not a chosen CRF's)
    settings.focusMaps = true;
    settings.focusMapDivisor = 2;
    const std::vector<fs::path> parts = cookShards(root / "views", root, 3, settings);
    const fs::path output = root / "out.lfa";
    test::writeText(output, "an older asset the merge must not touch");
    const auto untouched = [&] {
        CHECK(test::readBytes(output) == test::readBytes(root / "keep.txt"));
        CHECK(test::temporaryFileCount(root) == 0);
    };
    test::writeText(root / "keep.txt", "an older asset the merge must not touch");

    SECTION("missing") {
        CHECK_THAT(mergeError({parts[0], parts[2]}, output),
                   Catch::Contains("shard 2 of 3 is missing") && Catch::Contains("part-1-of-3.lfp (1/3)"));
        CHECK_THAT(mergeError({parts[0], root / "nowhere.lfp", parts[2]}, output),
                   Catch::Contains("nowhere.lfp"));
    }
    SECTION("duplicate") {
        fs::copy_file(parts[1], root / "copy.lfp");
        CHECK_THAT(mergeError({parts[0], parts[1], root / "copy.lfp", parts[2]}, output),
                   Catch::Contains("copy.lfp: is shard 2 of 3 again") &&
                       Catch::Contains("part-2-of-3.lfp is that shard"));
    }
    SECTION("corrupt") {
        std::vector<std::uint8_t> bytes = test::readBytes(parts[1]);
        bytes[bytes.size() / 2] ^= 0x5a;
        test::writeBytes(root / "corrupt.lfp", bytes);
        CHECK_THAT(mergeError({parts[0], root / "corrupt.lfp", parts[2]}, output),
                   Catch::Contains("corrupt.lfp:") && Catch::Contains("checksum mismatch"));
        bytes = test::readBytes(parts[1]);
        bytes.resize(bytes.size() - 7);
        test::writeBytes(root / "short.lfp", bytes);
        CHECK_THAT(mergeError({parts[0], root / "short.lfp", parts[2]}, output),
                   Catch::Contains("short.lfp: truncated"));
        CHECK_THAT(mergeError({parts[0], root / "keep.txt", parts[2]}, output),
                   Catch::Contains("keep.txt: not a partial cook"));
    }
    SECTION("other settings, another split, another light field, an asset") {
        cook::CookSettings other = settings;
        other.encode.crf = 20;
        cook::cookFolder(root / "views", root / "crf20.lfp", other, {}, {}, cook::Shard{2, 3});
        CHECK_THAT(mergeError({parts[0], root / "crf20.lfp", parts[2]}, output),
                   Catch::Contains("crf20.lfp: cooked with other settings than") &&
                       Catch::Contains("crf=20"));
        cook::cookFolder(root / "views", root / "of4.lfp", settings, {}, {}, cook::Shard{2, 4});
        CHECK_THAT(mergeError({parts[0], root / "of4.lfp", parts[2]}, output),
                   Catch::Contains("of4.lfp: is shard 2 of 4") && Catch::Contains("different splits"));
        const LightField brighter =
            makeSyntheticLightField(layeredScene(32, 32, 8), test::smallGrid(4, 4, 32, 32));
        writeLightFieldFolder(root / "other", brighter);
        cook::cookFolder(root / "other", root / "other.lfp", settings, {}, {}, cook::Shard{2, 3});
        CHECK_THAT(mergeError({parts[0], root / "other.lfp", parts[2]}, output),
                   Catch::Contains("other.lfp:") && Catch::Contains("different inputs"));
        writeLightFieldFolder(root / "wide",
                              makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(5, 4, 32, 32)));
        cook::cookFolder(root / "wide", root / "wide.lfp", settings, {}, {}, cook::Shard{2, 3});
        CHECK_THAT(mergeError({parts[0], root / "wide.lfp", parts[2]}, output),
                   Catch::Contains("wide.lfp: its grid (5 x 4 views of 32 x 32) differs"));
        cook::cookFolder(root / "views", root / "asset.lfa", settings);
        CHECK_THAT(mergeError({parts[0], root / "asset.lfa", parts[2]}, output),
                   Catch::Contains("asset.lfa: is an .lfa asset, not a partial cook"));
    }
    untouched();
    // And with every part, the merge works.
    cook::mergeFiles(parts, output);
    CHECK(lfa::Reader::open(output).hasCodedFocusMaps());
}

TEST_CASE("a sharded cook needs single-I", "[cook][shard]") {
    const LightField lightField = makeSyntheticLightField(planeScene(0.5f), test::smallGrid(3, 3, 16, 16));
    cook::CookSettings settings;
    settings.encode.scheme = codec::Scheme::AllIntra;
    CHECK_THROWS_WITH(cook::cookShardContents(lightField, settings, {1, 2}),
                      Catch::Contains("needs the single-i scheme"));
}

} // namespace lf
