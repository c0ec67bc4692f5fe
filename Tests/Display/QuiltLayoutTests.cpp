// Quilts in the Looking Glass convention (DESIGN §7): tile order and orientation, the file name, the presets.
#include "Display/DisplayPresets.hpp"
#include "Display/DisplayViews.hpp"
#include "Display/QuiltLayout.hpp"
#include "Render/CpuRenderer.hpp"
#include "TestGrids.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lf;
using namespace lf::display;

namespace {

// Label colour of view i: distinct per index in every channel.
std::array<std::uint8_t, 3> label(int i) {
    return {std::uint8_t(20 + 30 * i), std::uint8_t(230 - 25 * i), std::uint8_t(60 + 15 * i)};
}

// A grid of `columns` x 2 views, every view (c, r) a flat label(c) with a white marker in its top-left
// quarter: the index shows which view a tile holds, the marker which way up it is.
LightField labelledGrid(int columns, int width, int height) {
    LightField lightField;
    lightField.grid = test::smallGrid(columns, 2, width, height);
    lightField.grid.focusRange = FocusRange{-1.0f, 1.0f};
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < columns; ++c) {
            ImageRGBA8 view(width, height);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    std::uint8_t* p = view.pixel(x, y);
                    const bool marker = x < width / 4 && y < height / 4;
                    const auto colour = label(c);
                    for (int k = 0; k < 3; ++k)
                        p[k] = marker ? 255 : colour[std::size_t(k)];
                }
            lightField.views.push_back(view);
        }
    return lightField;
}

} // namespace

TEST_CASE("tile 0 is the bottom-left tile and rows go upward, padding right and top", "[display][quilt]") {
    QuiltLayout layout;
    layout.columns = 3;
    layout.rows = 2;
    layout.width = 100; // 33 px tiles, 1 px padding on the right
    layout.height = 45; // 22 px tiles, 1 px padding at the top
    layout.aspect = 1.5;
    CHECK(layout.tileWidth() == 33);
    CHECK(layout.tileHeight() == 22);
    const TileRect first = tileRect(layout, 0);
    CHECK(first.x == 0);
    CHECK(first.y == 45 - 22); // the bottom row of tiles ends on the image's bottom edge
    const TileRect third = tileRect(layout, 2);
    CHECK(third.x == 66);
    CHECK(third.y == 23);
    const TileRect fourth = tileRect(layout, 3); // the second row, above the first
    CHECK(fourth.x == 0);
    CHECK(fourth.y == 1);
    CHECK_THROWS_WITH(tileRect(layout, 6), Catch::Contains("outside the 6 views"));
}

TEST_CASE("a labelled grid gives a quilt whose tiles hold views 0..N-1 from the bottom left, upright",
          "[display][quilt]") {
    // 6 captured columns and 6 display views with a 1 degree cone: the views land on the columns (the cone's
    // tan spacing differs from even spacing by < 1e-4 columns), so each tile must be one label.
    const int views = 6;
    const LightField lightField = labelledGrid(views, 32, 24);
    CpuRenderer renderer(lightField);
    DisplayCameraSettings cameras;
    cameras.viewConeDegrees = 1.0;
    const DisplayViewSet set = renderDisplayViews(renderer, lightField.grid, views, cameras, FocusSettings{});
    const QuiltLayout layout = layoutForTiles(3, 2, 32, 24);
    const ImageRGBA8 quilt = quiltAt(set, layout, TileFit::Letterbox, 0.0f);
    REQUIRE(quilt.width == 96);
    REQUIRE(quilt.height == 48);

    for (int i = 0; i < views; ++i) {
        const int column = i % 3;
        const int rowFromBottom = i / 3;
        // Centre of the tile's lower-right part (away from the marker), in image rows top to bottom.
        const int x = column * 32 + 24;
        const int y = (1 - rowFromBottom) * 24 + 18;
        const std::uint8_t* p = quilt.pixel(x, y);
        INFO("tile " << i);
        for (int k = 0; k < 3; ++k)
            CHECK(int(p[k]) == int(label(i)[std::size_t(k)]));
        // The marker is in the tile's top-left quarter: the view is stored upright.
        const std::uint8_t* marker = quilt.pixel(column * 32 + 3, (1 - rowFromBottom) * 24 + 2);
        CHECK(int(marker[0]) == 255);
        CHECK(int(marker[1]) == 255);
        const std::uint8_t* belowMarker = quilt.pixel(column * 32 + 3, (1 - rowFromBottom) * 24 + 21);
        CHECK(int(belowMarker[0]) == int(label(i)[0]));
        // extractTile gives the same view back.
        const ImageRGBA8 tile = extractTile(quilt, layout, i);
        CHECK(int(tile.pixel(24, 18)[0]) == int(label(i)[0]));
    }
    CHECK(quiltFileName("labels", layout, ".png") == "labels_qs3x2a1.33333.png");
}

TEST_CASE("quilt file names carry _qs{C}x{R}a{aspect} and read back", "[display][quilt]") {
    const DisplayPreset& portrait = findPreset("portrait");
    CHECK(quiltFileName("scene", portrait.layout, ".png") == "scene_qs8x6a0.75.png");
    CHECK(quiltFileName("scene", findPreset("16").layout, ".png") == "scene_qs5x9a1.77778.png");
    CHECK(quiltFileName("scene", findPreset("go").layout, ".mp4") == "scene_qs11x6a0.5625.mp4");

    const auto info = parseQuiltFileName("/tmp/out/scene_qs8x6a0.75.png");
    REQUIRE(info);
    CHECK(info->columns == 8);
    CHECK(info->rows == 6);
    CHECK(info->aspect == 0.75);
    const auto noExtension = parseQuiltFileName("a_qs5x9a1.77778");
    REQUIRE(noExtension);
    CHECK(noExtension->aspect == 1.77778);
    CHECK_FALSE(parseQuiltFileName("scene.png"));
    CHECK_FALSE(parseQuiltFileName("scene_qs8x6.png"));
    CHECK_FALSE(parseQuiltFileName("scene_qs0x6a1.png"));
    CHECK_FALSE(parseQuiltFileName("scene_qs8x6a0.75junk.png"));
}

TEST_CASE("the presets match DESIGN section 7's table", "[display][quilt]") {
    struct Row {
        const char* name;
        int width, height, columns, rows;
        double aspect, cone;
    };
    const Row table[] = {
        {"portrait", 3360, 3360, 8, 6, 0.75, 40},       {"16", 4096, 4096, 5, 9, 1.77778, 40},
        {"32", 8192, 8192, 5, 9, 1.77778, 40},          {"8k", 8192, 8192, 5, 9, 1.77778, 40},
        {"65", 8192, 8192, 8, 9, 1.77778, 40},          {"go", 4092, 4092, 11, 6, 0.5625, 54},
        {"16-portrait", 5995, 6000, 11, 6, 0.5625, 50}, {"16-landscape", 5999, 5999, 7, 7, 1.77778, 50},
        {"32-portrait", 8184, 8184, 11, 6, 0.5625, 54}, {"32-landscape", 8190, 8190, 7, 7, 1.77778, 50},
    };
    REQUIRE(displayPresets().size() == std::size(table));
    for (const Row& row : table) {
        INFO(row.name);
        const DisplayPreset& preset = findPreset(row.name);
        CHECK(preset.layout.width == row.width);
        CHECK(preset.layout.height == row.height);
        CHECK(preset.layout.columns == row.columns);
        CHECK(preset.layout.rows == row.rows);
        CHECK(preset.layout.aspect == row.aspect);
        CHECK(preset.viewConeDegrees == row.cone);
        CHECK_NOTHROW(validate(preset.layout));
    }
    CHECK(findPreset("portrait").layout.viewCount() == 48);
    CHECK(findPreset("16").layout.viewCount() == 45);
    CHECK(findPreset("65").layout.viewCount() == 72);
    CHECK(findPreset("go").layout.viewCount() == 66);
    CHECK(findPreset("portrait").layout.tileWidth() == 420);
    CHECK(findPreset("portrait").layout.tileHeight() == 560);
    CHECK_THROWS_WITH(findPreset("huge"), Catch::Contains("portrait, 16, 32"));
}

TEST_CASE("unusable layouts are refused naming the problem", "[display][quilt]") {
    QuiltLayout layout{10, 11, 1000, 1000, 1.0};
    CHECK_THROWS_WITH(validate(layout), Catch::Contains("110 views; at most 100"));
    layout = {0, 3, 100, 100, 1.0};
    CHECK_THROWS_WITH(validate(layout), Catch::Contains("at least 1"));
    layout = {8, 6, 4, 4, 1.0};
    CHECK_THROWS_WITH(validate(layout), Catch::Contains("no pixel per tile"));
    layout = {2, 2, 40000, 100, 1.0};
    CHECK_THROWS_WITH(validate(layout), Catch::Contains("larger than"));
    const QuiltLayout good = layoutForTiles(2, 1, 4, 4);
    const ImageRGBA8 tile(3, 4);
    const ImageRGBA8 tiles[] = {tile, tile};
    CHECK_THROWS_WITH(assembleQuilt(good, tiles), Catch::Contains("3x4 px, the tiles are 4x4"));
}
