// --quality auto (Cook/QualitySearch.hpp): the sample window about the reference, the search's choice
// against what it measured, and shards that measure the same sample and so merge to the bytes of an
// unsharded cook. Small synthetic grids (a search renders its sample a dozen times on the CPU).
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Cook/CookMerge.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/QualitySearch.hpp"
#include "Core/TestFiles.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

namespace lf {

TEST_CASE("the quality sample is a 9 x 9 window about the reference, or up to 5 x 5 on smaller grids",
          "[cook][quality]") {
    // Stride 4 where a 9 x 9 window fits, moved inside the grid.
    const GridMetadata wide = test::smallGrid(11, 10, 8, 8);
    std::vector<std::uint32_t> views = cook::qualitySampleViews(wide, 5 * 11 + 5); // the centre, (5, 5)
    REQUIRE(views.size() == 81);
    CHECK(views.front() == 1 * 11 + 1); // (1, 1) .. (9, 9)
    CHECK(views.back() == 9 * 11 + 9);
    views = cook::qualitySampleViews(wide, 0); // a corner reference
    REQUIRE(views.size() == 81);
    CHECK(views.front() == 0);
    CHECK(views.back() == 8 * 11 + 8);
    // Stride 2 on a grid with fewer than 9 columns or rows.
    const GridMetadata grid = test::smallGrid(8, 9, 8, 8);
    views = cook::qualitySampleViews(grid, 4 * 8 + 4); // (4, 4)
    REQUIRE(views.size() == 25);
    CHECK(views.front() == 2 * 8 + 2); // (2, 2) .. (6, 6)
    CHECK(views.back() == 6 * 8 + 6);
    views = cook::qualitySampleViews(grid, 0); // a corner reference: the window moves inside the grid
    REQUIRE(views.size() == 25);
    CHECK(views.front() == 0);
    CHECK(views.back() == 4 * 8 + 4);
    // Even sides round down to odd (inputs at the window's even offsets); 3 is the least.
    CHECK(cook::qualitySampleViews(test::smallGrid(4, 3, 8, 8), 5).size() == 9);
    CHECK(cook::qualitySampleViews(test::smallGrid(2, 5, 8, 8), 4).empty());
    // Such a grid cooks at the fixed settings instead, and says so in its parameters (no "quality=auto").
    const LightField narrow = makeSyntheticLightField(planeScene(0.5f), test::smallGrid(2, 3, 16, 16));
    cook::CookSettings chosen;
    cook::cookContents(narrow, cook::CookSettings{}, {}, &chosen);
    CHECK_FALSE(chosen.maxLossDb);
    CHECK(cook::parametersText(chosen).find("quality=auto") == std::string::npos);
}

TEST_CASE("the search keeps the fewest sample bytes within the target loss", "[cook][quality]") {
    const LightField lightField =
        makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(5, 5, 32, 32));
    codec::EncodeSettings base;
    base.chroma = codec::ChromaFormat::Yuv444;
    const cook::QualityChoice choice = cook::chooseQuality(lightField, 12, base, 0.5);
    REQUIRE_FALSE(choice.tried.empty());
    CHECK(choice.tried.size() <= 12);
    INFO("chose CRF " << choice.encode.crf << " at " << choice.encode.bitDepth << " bits: " << choice.lossDb
                      << " dB");
    REQUIRE(choice.met);
    CHECK(choice.lossDb <= 0.5);
    // The choice is a measured candidate, and no other candidate within the target is smaller.
    const auto chosen = std::find_if(choice.tried.begin(), choice.tried.end(), [&](const auto& c) {
        return c.crf == choice.encode.crf && c.bitDepth == choice.encode.bitDepth;
    });
    REQUIRE(chosen != choice.tried.end());
    CHECK(chosen->lossDb == choice.lossDb);
    CHECK(chosen->decodedPsnr >= cook::kMinDecodedPsnr);
    for (const cook::QualityCandidate& candidate : choice.tried) {
        if (candidate.lossDb <= 0.5 && candidate.decodedPsnr >= cook::kMinDecodedPsnr) {
            CHECK(candidate.sampleBytes >= chosen->sampleBytes);
        }
    }
    // Both bit depths were searched.
    CHECK(std::any_of(choice.tried.begin(), choice.tried.end(),
                      [](const auto& c) { return c.bitDepth == 10; }));
    // A stricter target never chooses fewer bytes; the search is deterministic.
    const cook::QualityChoice strict = cook::chooseQuality(lightField, 12, base, 0.2);
    const auto bytesOf = [](const cook::QualityChoice& c) {
        return std::find_if(
                   c.tried.begin(), c.tried.end(),
                   [&](const auto& t) { return t.crf == c.encode.crf && t.bitDepth == c.encode.bitDepth; })
            ->sampleBytes;
    };
    CHECK(bytesOf(strict) >= bytesOf(choice));
    const std::vector<int> eight{8};
    const cook::QualityChoice eightBits = cook::chooseQuality(lightField, 12, base, 0.5, {}, eight);
    CHECK(eightBits.encode.bitDepth == 8);
    CHECK(std::all_of(eightBits.tried.begin(), eightBits.tried.end(),
                      [](const auto& c) { return c.bitDepth == 8; }));
}

TEST_CASE("shards of a --quality auto cook choose alike and merge to the unsharded file's bytes",
          "[cook][quality][shard]") {
    namespace fs = std::filesystem;
    const fs::path root = test::freshFolder("cook-quality-shards");
    writeLightFieldFolder(root / "views",
                          makeSyntheticLightField(layeredScene(32, 32), test::smallGrid(7, 5, 32, 32)));
    const cook::CookSettings settings; // the default: --quality auto
    const cook::CookResult whole = cook::cookFolder(root / "views", root / "whole.lfa", settings);
    REQUIRE(whole.settings.sampleLossDb);
    std::vector<fs::path> parts;
    for (int index = 1; index <= 2; ++index) {
        parts.push_back(root / ("part-" + std::to_string(index) + ".lfp"));
        const cook::CookResult shard =
            cook::cookFolder(root / "views", parts.back(), settings, {}, {}, cook::Shard{index, 2});
        CHECK(cook::parametersText(shard.settings) == cook::parametersText(whole.settings));
        // Every shard read the sample: the 5 x 5 views about the reference (3, 2), columns 1..5.
        for (int column = 1; column <= 5; ++column) {
            const fs::path view = root / "views" / ("0_" + std::to_string(column) + ".png");
            CHECK(std::find(shard.inputs.begin(), shard.inputs.end(), view) != shard.inputs.end());
        }
    }
    cook::mergeFiles(parts, root / "merged.lfa");
    CHECK(test::readBytes(root / "merged.lfa") == test::readBytes(root / "whole.lfa"));
    CHECK(lfa::Reader::open(root / "merged.lfa").metadata().cookerParameters ==
          cook::parametersText(whole.settings));
}

} // namespace lf
