// A light field folder's per-view depth (Asset/FolderViewDepth.hpp, docs/datasets.md "Per-view depth"):
// written and read back as disparity, and every bad input refused with the file named.
#include "Asset/FolderViewDepth.hpp"
#include "Asset/LightFieldLoader.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Fixtures.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <numbers>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

GridMetadata smallGrid() {
    GridMetadata grid;
    grid.columns = 3;
    grid.rows = 2;
    grid.width = 12;
    grid.height = 8;
    grid.spacingX = 0.01;
    grid.spacingY = 0.01;
    grid.fovX = std::numbers::pi / 3;
    grid.d0 = 0.5;
    return grid;
}

// View (c, r)'s depth: 2 + 0.1·c + 0.01·r m, none (0) in its top-left pixel.
std::vector<ImageF> depthsOf(const GridMetadata& grid) {
    std::vector<ImageF> depths;
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c) {
            ImageF depth(grid.width, grid.height, 1, 2.0f + 0.1f * float(c) + 0.01f * float(r));
            depth.at(0, 0) = 0.0f;
            depths.push_back(std::move(depth));
        }
    return depths;
}

std::filesystem::path folderWithDepth(const std::string& name) {
    const auto folder = test::freshFolder(name) / "lightfield";
    const GridMetadata grid = smallGrid();
    writeLightFieldFolder(folder, makeSyntheticLightField(layeredScene(grid.width, grid.height), grid));
    writeFolderViewDepth(folder, grid, depthsOf(grid));
    return folder;
}

} // namespace

TEST_CASE("View depth: a folder's depth reads back as each view's disparity", "[asset][view-depth]") {
    const auto folder = folderWithDepth("view-depth-roundtrip");
    CHECK(std::filesystem::exists(folder / "depth" / "1_2.pfm"));
    CHECK(test::temporaryFileCount(folder / "depth") == 0);
    const GridMetadata grid = loadGridMetadata(folder);
    std::vector<std::filesystem::path> read;
    const auto maps = readFolderViewDisparity(folder, grid, &read);
    REQUIRE(maps);
    CHECK(read.size() == 6);
    CHECK(maps->width == 12);
    CHECK(maps->height == 8);
    CHECK(maps->divisor == 1);
    REQUIRE(maps->maps.size() == 6);
    const double fx = grid.focalLengthX();
    for (int r = 0; r < grid.rows; ++r)
        for (int c = 0; c < grid.columns; ++c) {
            const ImageF& map = maps->maps[std::size_t(r * grid.columns + c)];
            REQUIRE(map.channels == 1);
            const double z = 2.0 + 0.1 * c + 0.01 * r;
            CHECK(map.at(5, 3) == Approx(0.01 * fx / z - 0.5).epsilon(1e-5));
            CHECK(map.at(0, 0) == Approx(-0.5)); // no geometry: infinitely far, d = −d0
        }
}

TEST_CASE("View depth: a folder without depth has none", "[asset][view-depth]") {
    const auto folder = test::freshFolder("view-depth-none") / "lightfield";
    const GridMetadata grid = smallGrid();
    writeLightFieldFolder(folder, makeSyntheticLightField(layeredScene(grid.width, grid.height), grid));
    CHECK_FALSE(readFolderViewDisparity(folder, grid));
    std::filesystem::create_directories(folder / "depth"); // an empty or unrelated depth/ is not depth
    test::writeText(folder / "depth" / "notes.txt", "not a map");
    CHECK_FALSE(readFolderViewDisparity(folder, grid));
}

TEST_CASE("View depth: rewriting a smaller grid removes the larger one's maps", "[asset][view-depth]") {
    const auto folder = folderWithDepth("view-depth-rewrite");
    GridMetadata smaller = smallGrid();
    smaller.columns = 2;
    writeFolderViewDepth(folder, smaller, depthsOf(smaller));
    CHECK_FALSE(std::filesystem::exists(folder / "depth" / "0_2.pfm"));
    CHECK(readFolderViewDisparity(folder, smaller)->maps.size() == 4);
}

TEST_CASE("View depth: bad maps are refused naming the file", "[asset][view-depth]") {
    const GridMetadata grid = smallGrid();
    SECTION("a missing map when others exist") {
        const auto folder = folderWithDepth("view-depth-missing");
        std::filesystem::remove(folder / "depth" / "1_0.pfm");
        CHECK_THROWS_WITH(readFolderViewDisparity(folder, grid), Contains("1_0.pfm") && Contains("missing"));
    }
    SECTION("a map outside the grid") {
        const auto folder = folderWithDepth("view-depth-outside");
        writePfm(folder / "depth" / "2_0.pfm", ImageF(12, 8, 1, 1.0f));
        CHECK_THROWS_WITH(readFolderViewDisparity(folder, grid), Contains("2_0.pfm") && Contains("outside"));
    }
    SECTION("a wrong size") {
        const auto folder = folderWithDepth("view-depth-size");
        writePfm(folder / "depth" / "0_1.pfm", ImageF(6, 4, 1, 1.0f));
        CHECK_THROWS_WITH(readFolderViewDisparity(folder, grid), Contains("0_1.pfm") && Contains("6 x 4"));
    }
    SECTION("three channels") {
        const auto folder = folderWithDepth("view-depth-channels");
        writePfm(folder / "depth" / "0_1.pfm", ImageF(12, 8, 3, 1.0f));
        CHECK_THROWS_WITH(readFolderViewDisparity(folder, grid), Contains("0_1.pfm") && Contains("x 3"));
    }
    SECTION("negative, infinite or NaN depth") {
        const auto folder = folderWithDepth("view-depth-values");
        for (float bad :
             {-1.0f, std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()}) {
            ImageF depth(12, 8, 1, 1.0f);
            depth.at(4, 2) = bad;
            writePfm(folder / "depth" / "1_1.pfm", depth);
            CHECK_THROWS_WITH(readFolderViewDisparity(folder, grid),
                              Contains("1_1.pfm") && Contains("(4, 2)") && Contains("finite and >= 0"));
        }
    }
    SECTION("an unreadable PFM") {
        const auto folder = folderWithDepth("view-depth-unreadable");
        test::writeText(folder / "depth" / "0_0.pfm", "P6\n12 8\n255\n");
        CHECK_THROWS_WITH(readFolderViewDisparity(folder, grid), Contains("0_0.pfm"));
        test::writeText(folder / "depth" / "0_0.pfm", "Pf\n12 8\n-1\nshort");
        CHECK_THROWS_WITH(readFolderViewDisparity(folder, grid), Contains("0_0.pfm"));
    }
    SECTION("no field of view to convert with") {
        const auto folder = folderWithDepth("view-depth-no-fov");
        GridMetadata unknown = grid;
        unknown.fovX = 0.0;
        CHECK_THROWS_WITH(readFolderViewDisparity(folder, unknown), Contains("fovX"));
    }
    SECTION("the writer refuses what the reader would") {
        const auto folder = test::freshFolder("view-depth-write-bad");
        std::vector<ImageF> depths = depthsOf(grid);
        depths[4].at(1, 1) = -2.0f;
        CHECK_THROWS_WITH(writeFolderViewDepth(folder, grid, depths), Contains("1_1.pfm"));
        depths.pop_back();
        CHECK_THROWS_WITH(writeFolderViewDepth(folder, grid, depths), Contains("5 maps"));
    }
}
