// Choosing the quality once for a sharded cook (Cook/QualityChoice.hpp): the record reads back as written,
// a malformed one is refused naming the file and line, shards that read a choice merge to the bytes of the
// unsharded auto cook, and a choice made for other settings or other views is refused. One small search.
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Cook/CookMerge.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/QualityChoice.hpp"
#include "Core/Error.hpp"
#include "Core/TestFiles.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

namespace lf {

namespace {

cook::QualityRecord handMadeRecord() {
    cook::QualityRecord record;
    record.cooker = "lightfield 9.9.9";
    record.request = "quality=auto max-loss=0.5 bit-depth=chosen codec=vp9";
    record.grid = "5x5 view=8x8 spacing=1,1 fov=0 d0=0 focus=auto reference=2,2";
    record.sample = {{1, 0, 0x0123456789abcdefull}, {4, 3, 0xfedcba9876543210ull}};
    record.chosen = cook::ChosenQuality{18, 10, 0.1 + 0.2 + 1e-13, true}; // no short decimal form
    cook::QualityCandidate candidate;
    candidate.crf = 32;
    candidate.bitDepth = 8;
    candidate.sampleBytes = 1234;
    candidate.lossDb = std::numeric_limits<double>::infinity();
    candidate.decodedPsnr = 40.125;
    record.tried = {candidate};
    return record;
}

std::string withLine(const std::string& text, const std::string& from, const std::string& to) {
    std::string out = text;
    const std::size_t at = out.find(from);
    REQUIRE(at != std::string::npos);
    out.replace(at, from.size(), to);
    return out;
}

} // namespace

TEST_CASE("a quality choice reads back exactly, and a malformed one is refused naming the file and the line",
          "[cook][quality]") {
    const cook::QualityRecord record = handMadeRecord();
    const std::string text = cook::formatQualityRecord(record);
    const cook::QualityRecord back = cook::parseQualityRecord(text, "q.txt");
    CHECK(back.source == "q.txt");
    CHECK(back.cooker == record.cooker);
    CHECK(back.request == record.request);
    CHECK(back.grid == record.grid);
    REQUIRE(back.sample.size() == 2);
    CHECK(back.sample[1].column == 4);
    CHECK(back.sample[1].row == 3);
    CHECK(back.sample[1].hash == 0xfedcba9876543210ull);
    REQUIRE(back.chosen);
    CHECK(back.chosen->crf == 18);
    CHECK(back.chosen->bitDepth == 10);
    CHECK(back.chosen->lossDb == record.chosen->lossDb); // bit for bit: it goes into the cooker parameters
    CHECK(back.chosen->met);
    REQUIRE(back.tried.size() == 1);
    CHECK(std::isinf(back.tried[0].lossDb));
    CHECK(back.tried[0].sampleBytes == 1234);
    CHECK(cook::formatQualityRecord(back) == text);

    using Catch::Contains;
    const auto refused = [](const std::string& bad, const std::string& what) {
        CHECK_THROWS_WITH(cook::parseQualityRecord(bad, "q.txt"), Contains("'q.txt'") && Contains(what));
    };
    refused("", "is not a quality choice");
    refused("lightfield-quality-choice 2\n", "is not a quality choice");
    refused(text.substr(0, text.size() - 1), "is truncated");
    refused(text.substr(0, text.find("grid ")), "has no 'grid' line");
    refused(withLine(text, "request ", "requests "), "line 3: expected 'request ...'");
    refused(withLine(text, "sample 4,3 fedcba9876543210", "sample 4,3 fedcba98"),
            "line 6: expected 'sample C,R HASH'");
    refused(withLine(text, "sample 1,0", "sample 1;0"), "line 5: expected 'sample C,R HASH'");
    refused(withLine(text, "crf=18", "crf=eighteen"), "line 7: crf='eighteen' is not a number");
    refused(withLine(text, "bit-depth=10 loss", "bit-depth=12 loss"), "is not a quality the search chooses");
    refused(withLine(text, " met=yes", ""), "line 7: 'met=' is missing");
    refused(withLine(text, "met=yes", "met=maybe"), "met='maybe' is not yes or no");
    refused(withLine(text, "met=yes", "met=yes extra=1"), "line 7: unexpected 'extra=1'");
    refused(text + "sample 0,0 0123456789abcdef\n", "'sample' is not expected here");
    refused(text + "colour blue\n", "'colour' is not expected here");
    refused(text.substr(0, text.find("\nchosen ") + 1), "has sample views but no chosen quality");
    const auto folder = test::freshFolder("quality-choice-files");
    CHECK_THROWS_WITH(cook::readQualityRecord(folder / "none.txt"),
                      Contains("none.txt") && Contains("cannot be read"));
    test::writeText(folder / "huge.txt", text + std::string(1 << 20, '#'));
    CHECK_THROWS_WITH(cook::readQualityRecord(folder / "huge.txt"),
                      Contains("huge.txt") && Contains("not a quality choice"));
}

TEST_CASE("shards that read a quality chosen once merge to the auto cook's bytes, and a stale or mismatched "
          "choice is refused",
          "[cook][quality][shard]") {
    namespace fs = std::filesystem;
    using Catch::Contains;
    const fs::path root = test::freshFolder("cook-quality-choice");
    writeLightFieldFolder(root / "views",
                          makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(7, 5, 32, 32)));
    const cook::CookSettings settings; // the default: --quality auto
    const cook::QualityChoiceResult choice =
        cook::chooseQualityFile(root / "views", root / "q.txt", settings);
    REQUIRE(choice.record.chosen);
    CHECK(choice.record.sample.size() == 25); // the 5 x 5 window, columns 1..5: read, and only those views
    CHECK(choice.inputs.size() == 26);        // with the sidecar
    CHECK(std::find(choice.inputs.begin(), choice.inputs.end(), root / "views" / "0_0.png") ==
          choice.inputs.end());

    cook::CookSettings fromChoice = settings;
    fromChoice.qualityFrom =
        std::make_shared<const cook::QualityRecord>(cook::readQualityRecord(root / "q.txt"));
    std::vector<fs::path> parts;
    for (int index = 1; index <= 2; ++index) {
        parts.push_back(root / ("part-" + std::to_string(index) + ".lfp"));
        const cook::CookResult shard =
            cook::cookFolder(root / "views", parts.back(), fromChoice, {}, {}, cook::Shard{index, 2});
        CHECK(shard.settings.encode.crf == choice.record.chosen->crf);
        CHECK(shard.settings.sampleLossDb == choice.record.chosen->lossDb);
    }
    cook::mergeFiles(parts, root / "merged.lfa");
    cook::cookFolder(root / "views", root / "whole.lfa", settings); // searches itself
    CHECK(test::readBytes(root / "merged.lfa") == test::readBytes(root / "whole.lfa"));

    // Other settings: refused, naming what the choice was made for.
    cook::CookSettings stricter = fromChoice;
    stricter.maxLossDb = 0.3;
    CHECK_THROWS_WITH(
        cook::cookFolder(root / "views", root / "x.lfp", stricter, {}, {}, cook::Shard{1, 2}),
        Contains("'" + (root / "q.txt").string() + "' was chosen for 'quality=auto max-loss=0.5") &&
            Contains("this cook asks for 'quality=auto max-loss=0.3 "));
    cook::CookSettings otherReference = fromChoice;
    otherReference.reference = std::pair{2, 2};
    CHECK_THROWS_WITH(
        cook::cookFolder(root / "views", root / "x.lfp", otherReference, {}, {}, cook::Shard{1, 2}),
        Contains("was chosen for the grid") && Contains("reference=3,2") && Contains("reference=2,2"));
    // A view outside the sample changed: the choice still holds (the unsharded cook would choose alike).
    fs::copy_file(root / "views" / "0_1.png", root / "views" / "0_0.png",
                  fs::copy_options::overwrite_existing);
    CHECK_NOTHROW(cook::cookFolder(root / "views", root / "x.lfp", fromChoice, {}, {}, cook::Shard{1, 2}));
    // A sample view changed: stale, refused naming the view, and nothing written.
    fs::remove(root / "x.lfp");
    fs::copy_file(root / "views" / "0_1.png", root / "views" / "3_4.png",
                  fs::copy_options::overwrite_existing);
    CHECK_THROWS_WITH(cook::cookFolder(root / "views", root / "x.lfp", fromChoice, {}, {}, cook::Shard{2, 2}),
                      Contains("is stale: view 4,3 of the input differs"));
    CHECK_FALSE(fs::exists(root / "x.lfp"));
    CHECK(test::temporaryFileCount(root) == 0);
}

TEST_CASE(
    "a folder whose grid size comes from its file names reads only the sample to choose, and its listing",
    "[cook][quality]") {
    namespace fs = std::filesystem;
    const fs::path root = test::freshFolder("cook-quality-choice-names");
    writeLightFieldFolder(root / "views",
                          makeSyntheticLightField(planeScene(0.5f), test::smallGrid(4, 4, 16, 16)));
    fs::remove(root / "views" / "lightfield.json"); // the size is then the names' largest row and column
    const cook::QualityChoiceResult choice = cook::chooseQualityFile(root / "views", root / "q.txt", {});
    REQUIRE(choice.record.chosen);
    CHECK(choice.record.grid.rfind("4x4 ", 0) == 0);
    CHECK(choice.record.sample.size() == 9);
    // The 9 sample views and the folder itself: a view added or removed changes the grid, so the listing is
    // an input of the choice (a build re-chooses when the folder changes).
    CHECK(choice.inputs.size() == 10);
    CHECK(std::find(choice.inputs.begin(), choice.inputs.end(), root / "views") != choice.inputs.end());
}

TEST_CASE("a fixed quality's choice records that there is nothing to choose", "[cook][quality]") {
    namespace fs = std::filesystem;
    const fs::path root = test::freshFolder("cook-quality-choice-fixed");
    writeLightFieldFolder(root / "views",
                          makeSyntheticLightField(planeScene(0.5f), test::smallGrid(3, 3, 16, 16)));
    cook::CookSettings fixed;
    fixed.maxLossDb.reset();
    fixed.encode.crf = 30;
    const cook::QualityChoiceResult choice = cook::chooseQualityFile(root / "views", root / "q.txt", fixed);
    CHECK_FALSE(choice.record.chosen);
    CHECK(choice.record.sample.empty());
    CHECK(choice.inputs.size() <= 2); // the sidecar and the view whose header gave the size: no view decoded
    cook::CookSettings fromChoice = fixed;
    fromChoice.qualityFrom =
        std::make_shared<const cook::QualityRecord>(cook::readQualityRecord(root / "q.txt"));
    cook::cookFolder(root / "views", root / "a.lfa", fromChoice);
    cook::cookFolder(root / "views", root / "b.lfa", fixed);
    CHECK(test::readBytes(root / "a.lfa") == test::readBytes(root / "b.lfa"));
    // An auto cook does not take a fixed quality's file for a choice.
    cook::CookSettings autoFromFixed; // --quality auto
    autoFromFixed.qualityFrom = fromChoice.qualityFrom;
    CHECK_THROWS_WITH(cook::cookFolder(root / "views", root / "c.lfa", autoFromFixed),
                      Catch::Contains("was chosen for 'quality=fixed crf=30"));
}

} // namespace lf
