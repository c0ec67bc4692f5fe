// The scene host straight into a quilt (issue 14 item 4, must-show 4): the gallery's light fields drawn by
// the node for every camera of a display in one execute, each camera a viewport (tile) of the quilt; every
// tile matches the same camera drawn alone into a tile-sized target. 6 small tiles here (a single-view
// execute of the gallery costs seconds on lavapipe whatever its size); docs/benchmarks.md has the 45-view
// quilt and the GPU time per view.
#include "Core/ImageIO.hpp"
#include "Core/TestFiles.hpp"
#include "Display/QuiltLayout.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "SceneFixtures.hpp"
#include "SceneHost.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lf;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path gallery() {
    return std::filesystem::path(LF_CONTENT_SCENES) / "gallery.gltf";
}

// How much a tile's pixels vary: a tile of the sky alone, or all black, would be ~0.
double tileSpread(const ImageRGBA8& quilt, const display::TileRect& rect) {
    double sum = 0.0, squares = 0.0;
    for (int y = 0; y < rect.height; ++y)
        for (int x = 0; x < rect.width; ++x) {
            const double v = quilt.pixel(rect.x + x, rect.y + y)[1];
            sum += v;
            squares += v * v;
        }
    const double n = double(rect.width) * rect.height;
    return std::sqrt(std::max(0.0, squares / n - (sum / n) * (sum / n)));
}

} // namespace

TEST_CASE("host --quilt: 6 cameras in one node execute, each tile equal to its camera drawn alone",
          "[scene][host][quilt][node]") {
    if (!std::filesystem::exists(gallery())) {
        SUCCEED("skipped: the build's gallery scene is missing: " << gallery().string());
        return;
    }
    const auto folder = test::freshFolder("scene-host-quilt");
    host::HostSettings settings;
    settings.scene = gallery();
    settings.out = folder;
    settings.width = 40; // each tile
    settings.height = 24;
    settings.frames = 1;
    settings.stills = {0};
    settings.noVideo = true;
    settings.quilt = "3x2";
    settings.quiltCheck = true;
    settings.device = test::testContextOptions();
    const host::HostResult result = host::runHost(settings);
    const display::QuiltLayout layout = display::layoutForTiles(3, 2, 40, 24);
    REQUIRE(result.validationMessages == 0);
    REQUIRE(result.quilt);
    REQUIRE_THAT(result.lightFields, Contains("drawn by the render-graph node"));
    CHECK(result.quilt->views == 6);
    INFO("worst tile " << result.quilt->worstTile << ": " << result.quilt->minPsnr << " dB");
    CHECK(result.quilt->minPsnr >= 50.0);
    CHECK(result.quilt->lightFieldMsPerView >= 0.0);
    CHECK(result.quilt->aloneMsPerView >= 0.0);
    // Memory per view: a camera of the quilt holds at most the focus maps of a camera drawn alone (maps at
    // its viewport's size, for the instances it saw; the alone node drew all 6 into one camera's maps), while
    // the assets' views are held once for all of them.
    CHECK(result.quilt->aloneFocusMapBytes > 0);
    CHECK(result.quilt->focusMapBytes > result.quilt->aloneFocusMapBytes);
    CHECK(result.quilt->focusMapBytes <= 6 * result.quilt->aloneFocusMapBytes);
    CHECK(result.quilt->assetBytes > result.quilt->focusMapBytes);
    CHECK(result.quilt->targetBytes == std::uint64_t(layout.width) * layout.height * 8);

    REQUIRE(result.stills.size() == 1);
    CHECK(result.stills[0].filename() == "frame_0000_qs3x2a1.66667.png");
    const ImageRGBA8 quilt = loadImage(result.stills[0]);
    REQUIRE(quilt.width == layout.width);
    REQUIRE(quilt.height == layout.height);
    // Every tile holds a picture, and the outermost cameras see differently (parallax): not one camera 6
    // times.
    for (int i = 0; i < 6; ++i) {
        INFO("tile " << i);
        CHECK(tileSpread(quilt, display::tileRect(layout, i)) > 5.0);
    }
    CHECK(display::extractTile(quilt, layout, 0).rgba != display::extractTile(quilt, layout, 5).rgba);
}

TEST_CASE("host --quilt: bad presets and calibrations are named", "[scene][host][quilt][errors]") {
    if (!std::filesystem::exists(gallery())) {
        SUCCEED("skipped: the build's gallery scene is missing");
        return;
    }
    const auto folder = test::freshFolder("scene-host-quilt-errors");
    host::HostSettings settings;
    settings.scene = gallery();
    settings.out = folder;
    settings.width = 16;
    settings.height = 16;
    settings.frames = 1;
    settings.noVideo = true;
    settings.device = test::testContextOptions();
    settings.quilt = "huge";
    CHECK_THROWS_WITH(host::runHost(settings), Contains("huge") && Contains("portrait"));
    settings.quilt = "11x11";
    CHECK_THROWS_WITH(host::runHost(settings), Contains("121"));
    settings.quilt = "2x1";
    settings.lenticular = folder / "missing.json";
    CHECK_THROWS_WITH(host::runHost(settings), Contains("missing.json"));
    test::writeText(folder / "noslope.json",
                    R"({"pitch": 50, "center": 0, "DPI": 300, "screenW": 64, "screenH": 48})");
    settings.lenticular = folder / "noslope.json";
    CHECK_THROWS_WITH(host::runHost(settings), Contains("'slope'"));
}
