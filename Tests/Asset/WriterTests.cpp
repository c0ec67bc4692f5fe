#include "Asset/LightFieldLoader.hpp"
#include "Asset/LightFieldWriter.hpp"
#include "Asset/SyntheticScene.hpp"
#include "Core/Error.hpp"
#include "Fixtures.hpp"

#include <catch2/catch.hpp>

#include <numbers>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

LightField smallSynthetic(int columns, int rows) {
    GridMetadata grid;
    grid.columns = columns;
    grid.rows = rows;
    grid.width = 24;
    grid.height = 16;
    grid.spacingX = 0.01;
    grid.spacingY = 0.02;
    grid.fovX = std::numbers::pi / 3;
    grid.d0 = 0.75;
    return makeSyntheticLightField(layeredScene(24, 16), grid);
}

} // namespace

TEST_CASE("Writer: a written folder loads back with the same views and metadata", "[asset][writer]") {
    const auto folder = test::freshFolder("writer-roundtrip") / "out";
    const LightField original = smallSynthetic(3, 2);
    writeLightFieldFolder(folder, original);
    CHECK(std::filesystem::exists(folder / "1_2.png"));
    CHECK(std::filesystem::exists(folder / "lightfield.json"));
    CHECK(test::temporaryFileCount(folder) == 0);
    const LightField loaded = loadLightField(folder);
    CHECK(loaded.grid.columns == 3);
    CHECK(loaded.grid.rows == 2);
    CHECK(loaded.grid.width == 24);
    CHECK(loaded.grid.spacingX == Approx(0.01));
    CHECK(loaded.grid.spacingY == Approx(0.02));
    CHECK(loaded.grid.fovX == Approx(std::numbers::pi / 3));
    CHECK(loaded.grid.d0 == Approx(0.75));
    CHECK(loaded.grid.focusRange == original.grid.focusRange);
    for (std::size_t i = 0; i < original.views.size(); ++i) {
        CHECK(loaded.views[i].rgba == original.views[i].rgba);
    }
}

TEST_CASE("Writer: rewriting a light field folder removes stale views", "[asset][writer]") {
    const auto folder = test::freshFolder("writer-rewrite");
    writeLightFieldFolder(folder, smallSynthetic(4, 3));
    test::writeText(folder / "notes.txt", "kept");
    writeLightFieldFolder(folder, smallSynthetic(2, 2));
    CHECK_FALSE(std::filesystem::exists(folder / "2_3.png"));
    CHECK_FALSE(std::filesystem::exists(folder / "0_2.png"));
    CHECK(std::filesystem::exists(folder / "notes.txt"));
    const LightField loaded = loadLightField(folder);
    CHECK(loaded.grid.columns == 2);
    CHECK(loaded.grid.rows == 2);
}

TEST_CASE("Writer: refuses folders that are not light field folders", "[asset][writer]") {
    const auto folder = test::freshFolder("writer-refuse");
    test::writeText(folder / "photo.jpg", "precious");
    CHECK_THROWS_WITH(writeLightFieldFolder(folder, smallSynthetic(2, 2)),
                      Contains("refusing") && Contains("not empty") && Contains("lightfield.json"));
    CHECK_FALSE(std::filesystem::exists(folder / "0_0.png"));
    test::writeText(folder / "file", "x");
    CHECK_THROWS_WITH(writeLightFieldFolder(folder / "file", smallSynthetic(2, 2)),
                      Contains("is not a folder"));
    LightField broken = smallSynthetic(2, 2);
    broken.views.pop_back();
    CHECK_THROWS_WITH(writeLightFieldFolder(folder / "new", broken), Contains("3 views for a 2 x 2 grid"));
}
