// The cook stores each view's own disparity (docs/asset-format.md, "View-disparity section"): from maps in
// memory or a folder's depth/, by default, within half a code of the input; left out on request; sharded
// cooks carry their views' maps and merge to the whole cook's bytes.
#include "Asset/FolderViewDepth.hpp"
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaWriter.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Cook/CookMerge.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/ViewDisparityCoding.hpp"
#include "Core/Error.hpp"
#include "Core/TestFiles.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace lf {
namespace {

namespace fs = std::filesystem;

// 4 x 3 views of 32 x 24 px with a camera (the depth <-> disparity conversion needs fx): the layered scene's
// background at d = -1 and its two rectangles at 0.5 and 1.5; the grid's range [-1.2, 1.0] leaves the
// nearest rectangle beyond it and its margin (coded at the code range's near end).
GridMetadata depthGrid() {
    GridMetadata grid = test::smallGrid(4, 3, 32, 24);
    grid.spacingX = 0.05;
    grid.spacingY = 0.05;
    grid.fovX = 0.9;
    grid.d0 = 2.0;
    grid.focusRange = FocusRange{-1.2f, 1.0f};
    return grid;
}

ViewDisparityMaps truthOf(const SyntheticScene& scene, const GridMetadata& grid) {
    ViewDisparityMaps maps;
    maps.width = grid.width;
    maps.height = grid.height;
    for (int row = 0; row < grid.rows; ++row) {
        for (int column = 0; column < grid.columns; ++column) {
            maps.maps.push_back(syntheticDisparity(scene, grid, float(column), float(row)));
        }
    }
    return maps;
}

// Every decoded sample against the input: within half a code where the input is inside the code range, at
// the range's near end beyond it, and -d0 ("no geometry") at or beyond its far end (code 0).
void requireWithinHalfCode(const ViewDisparityMaps& decoded, const ViewDisparityMaps& truth,
                           const GridMetadata& grid) {
    const FocusRange& scan = *grid.focusRange;
    const FocusRange range = cook::viewDisparityCodeRange(scan);
    const float halfCode = 0.5f * (range.max - range.min) / 255.0f + 1e-5f;
    REQUIRE(decoded.maps.size() == truth.maps.size());
    REQUIRE(decoded.width == truth.width);
    std::size_t worst = 0;
    float worstError = 0.0f;
    for (std::size_t v = 0; v < truth.maps.size(); ++v) {
        for (std::size_t i = 0; i < truth.maps[v].data.size(); ++i) {
            const float d = truth.maps[v].data[i];
            const float expected = d < range.min + halfCode ? float(-grid.d0) : std::min(d, range.max);
            const float error = std::abs(decoded.maps[v].data[i] - expected);
            if (error > worstError) {
                worstError = error;
                worst = v;
            }
        }
    }
    INFO("worst error " << worstError << " px (view " << worst << "), half a code " << halfCode);
    CHECK(worstError <= halfCode);
}

} // namespace

TEST_CASE("the cook stores each view's disparity from maps in memory, within half a code",
          "[cook][view-depth]") {
    const GridMetadata grid = depthGrid();
    const SyntheticScene scene = layeredScene(32, 24);
    const LightField lightField = makeSyntheticLightField(scene, grid);
    ViewDisparityMaps truth = truthOf(scene, grid);
    truth.maps[5].data[0] = float(-grid.d0); // a sample that saw no geometry
    cook::CookSettings settings;
    settings.maxLossDb.reset();
    const lfa::Contents contents = cook::cookContents(lightField, settings, {}, nullptr, &truth);
    REQUIRE(contents.viewDisparity);
    CHECK_THAT(contents.metadata.cookerParameters, Catch::EndsWith(" view-depth=lossless,8-bit,1/1"));
    const lfa::Reader reader = lfa::Reader::fromBytes(lfa::serialize(contents), "depth.lfa");
    CHECK(reader.minorVersion() == 2);
    const ViewDisparityMaps decoded = cook::decodeViewDisparity(reader);
    CHECK(decoded.maps[5].data[0] == float(-grid.d0)); // code 0 reads back as "no geometry"
    requireWithinHalfCode(decoded, truth, grid);
    const float nearEnd = cook::viewDisparityCodeRange(*grid.focusRange).max;
    CHECK(std::count(decoded.maps[5].data.begin(), decoded.maps[5].data.end(), nearEnd) > 0);

    settings.viewDisparity = false;
    const lfa::Contents without = cook::cookContents(lightField, settings, {}, nullptr, &truth);
    CHECK_FALSE(without.viewDisparity);
    CHECK(lfa::Reader::fromBytes(lfa::serialize(without)).minorVersion() == 1);
    CHECK_THAT(without.metadata.cookerParameters, !Catch::Contains("view-depth"));

    ViewDisparityMaps wrong = truth;
    wrong.maps.pop_back();
    settings.viewDisparity = true;
    CHECK_THROWS_WITH(cook::cookContents(lightField, settings, {}, nullptr, &wrong),
                      Catch::Contains("11 maps of 32 x 24 at divisor 1 do not fit the 4 x 3 grid"));
}

TEST_CASE("view disparity coded as VP9 video decodes through the view decoder", "[cook][view-depth]") {
    const GridMetadata grid = depthGrid();
    const SyntheticScene scene = layeredScene(32, 24);
    const ViewDisparityMaps truth = truthOf(scene, grid);
    for (const int bits : {8, 10}) {
        cook::ViewDisparityCoding coding;
        coding.lossless = false;
        coding.crf = 4;
        coding.bitDepth = bits;
        lfa::Contents contents = cook::cookContents(makeSyntheticLightField(scene, grid), [] {
            cook::CookSettings s;
            s.maxLossDb.reset();
            return s;
        }());
        std::vector<std::uint32_t> views;
        for (std::uint32_t v = 0; v < 12; ++v) {
            views.push_back(v);
        }
        contents.viewDisparity = cook::codeViewDisparity(truth, grid, *grid.focusRange, 5, views, coding);
        const lfa::Reader reader = lfa::Reader::fromBytes(lfa::serialize(contents));
        CHECK_FALSE(reader.viewDisparity().lossless);
        CHECK(reader.viewDisparity().stream.bitDepth == bits);
        const cook::DisparityError e =
            cook::disparityError(truth, cook::decodeViewDisparity(reader), *grid.focusRange);
        INFO(bits << "-bit: max " << e.max << " steps, p99 " << e.p99);
        CHECK(e.samples > 0);
        CHECK(e.p99 < 1.0); // lossy: the figures are docs/benchmarks.md's; here, that it decodes at all
    }
}

TEST_CASE("a folder's depth is cooked by default, per shard, and the merge is the whole cook's bytes",
          "[cook][view-depth][shard]") {
    const fs::path root = test::freshFolder("cook-view-depth");
    const GridMetadata grid = depthGrid();
    const SyntheticScene scene = layeredScene(32, 24);
    writeLightFieldFolder(root / "views", makeSyntheticLightField(scene, grid));
    const ViewDisparityMaps truth = truthOf(scene, grid);
    std::vector<ImageF> depths;
    for (const ImageF& map : truth.maps) {
        ImageF depth(map.width, map.height, 1);
        for (std::size_t i = 0; i < map.data.size(); ++i) {
            depth.data[i] = float(grid.depthFromDisparity(double(map.data[i])));
        }
        depths.push_back(depth);
    }
    writeFolderViewDepth(root / "views", grid, depths);

    cook::CookSettings settings;
    settings.maxLossDb.reset();
    const cook::CookResult whole = cook::cookFolder(root / "views", root / "whole.lfa", settings);
    CHECK(whole.viewDisparityBytes > 0);
    REQUIRE(whole.viewDisparityError);
    CHECK(whole.viewDisparityError->max < 0.1); // hypothesis steps: half a code is 0.07
    CHECK(whole.viewDisparityError->beyondInside == 0);
    CHECK(std::count_if(whole.inputs.begin(), whole.inputs.end(),
                        [](const fs::path& p) { return p.parent_path().filename() == "depth"; }) == 12);
    const ViewDisparityMaps decoded = cook::decodeViewDisparity(lfa::Reader::open(root / "whole.lfa"));
    requireWithinHalfCode(decoded, *readFolderViewDisparity(root / "views", grid), grid);

    std::vector<fs::path> parts;
    for (int index = 1; index <= 3; ++index) {
        parts.push_back(root / ("part-" + std::to_string(index) + ".lfp"));
        const cook::CookResult part =
            cook::cookFolder(root / "views", parts.back(), settings, {}, {}, cook::Shard{index, 3});
        CHECK(part.viewDisparityBytes > 0);
        const lfa::Reader reader = lfa::Reader::openPartial(parts.back());
        CHECK(reader.viewDisparity().packets.size() == reader.packetCount());
    }
    cook::mergeFiles(parts, root / "merged.lfa");
    CHECK(test::readBytes(root / "merged.lfa") == test::readBytes(root / "whole.lfa"));

    // A part without view depth does not merge with parts that have it.
    settings.viewDisparity = false;
    cook::cookFolder(root / "views", root / "bare-2.lfp", settings, {}, {}, cook::Shard{2, 3});
    const std::vector<fs::path> mixed{parts[0], root / "bare-2.lfp", parts[2]};
    CHECK_THROWS_WITH(cook::mergeFiles(mixed, root / "mixed.lfa"),
                      Catch::Contains("bare-2.lfp") && Catch::Contains("cooked with other settings"));
    const cook::CookResult bare = cook::cookFolder(root / "views", root / "bare.lfa", settings);
    CHECK(bare.viewDisparityBytes == 0);
    CHECK_FALSE(lfa::Reader::open(root / "bare.lfa").hasViewDisparity());
}

} // namespace lf
