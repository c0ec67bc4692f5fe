// The lenticular interleave (thesis Eq. 4.3): pixels checked by hand, and the GPU pass against the CPU
// reference for three calibrations (one mirrored, one BGR with letterboxing and zero-parallax shifts).
#include "Display/GpuInterleave.hpp"
#include "Display/Interleave.hpp"
#include "DisplayFixtures.hpp"
#include "Gpu/GpuTestSupport.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <vector>

using namespace lf;
using namespace lf::display;

namespace {

// 3 x 2 tiles of 20 x 10 px (aspect 2, the panel's): tile v is the flat colour of view v.
std::array<std::uint8_t, 3> viewColour(int v) {
    return {std::uint8_t(10 * v + 5), std::uint8_t(100 + 10 * v), std::uint8_t(200 - 10 * v)};
}

ImageRGBA8 flatQuilt(const QuiltLayout& layout) {
    std::vector<ImageRGBA8> tiles;
    for (int v = 0; v < layout.viewCount(); ++v) {
        ImageRGBA8 tile(layout.tileWidth(), layout.tileHeight());
        for (int y = 0; y < tile.height; ++y)
            for (int x = 0; x < tile.width; ++x)
                for (int c = 0; c < 3; ++c)
                    tile.pixel(x, y)[c] = viewColour(v)[std::size_t(c)];
        tiles.push_back(tile);
    }
    return assembleQuilt(layout, tiles);
}

// The calibration of CalibrationTests: p = 8, t = 0.375, s = 1/300, c = 0.1 on a 100 x 50 panel.
Calibration handCalibration() {
    Calibration calibration;
    calibration.pitch = 10.0;
    calibration.slope = 4.0 / 3.0;
    calibration.center = 0.1;
    calibration.dpi = 100.0;
    calibration.screenWidth = 100;
    calibration.screenHeight = 50;
    return calibration;
}

int maxDifference(const ImageRGBA8& a, const ImageRGBA8& b, int* differing) {
    int worst = 0;
    *differing = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        const int d = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
        worst = std::max(worst, d);
        *differing += d != 0;
    }
    return worst;
}

} // namespace

TEST_CASE("interleaved pixels checked by hand, subpixel by subpixel", "[display][interleave]") {
    // Panel pixel (3, 39): x = 3.5/100 = 0.035, y = (50 − 1 − 39 + 0.5)/50 = 0.21, so y·t = 0.07875 and
    //   h = 0: (0.035 + 0.07875)·8 − 0.1 = 0.81      → frac 0.81   · 6 = 4.86 → view 4
    //   h = 1: 0.81 + 8/300 = 0.83667                → 5.02 → view 5
    //   h = 2: 0.81 + 16/300 = 0.86333               → 5.18 → view 5
    // Pixel (5, 39): x = 0.055 → 0.97 → 5.82 → view 5; 0.99667 → 5.98 → 5; 1.02333 → frac 0.02333 → 0.14 → 0.
    const QuiltLayout layout = layoutForTiles(3, 2, 20, 10);
    const Calibration calibration = handCalibration();
    const shader::InterleavePush pc = interleaveConstants(layout, calibration);
    CHECK(interleaveView(pc, 3, 39, 0) == 4);
    CHECK(interleaveView(pc, 3, 39, 1) == 5);
    CHECK(interleaveView(pc, 3, 39, 2) == 5);
    CHECK(interleaveView(pc, 5, 39, 0) == 5);
    CHECK(interleaveView(pc, 5, 39, 1) == 5);
    CHECK(interleaveView(pc, 5, 39, 2) == 0);

    const ImageRGBA8 quilt = flatQuilt(layout);
    const ImageRGBA8 panel = interleave(quilt, layout, calibration);
    REQUIRE(panel.width == 100);
    REQUIRE(panel.height == 50);
    // RGB panel: R from the view of subpixel 0, G of subpixel 1, B of subpixel 2.
    CHECK(int(panel.pixel(3, 39)[0]) == viewColour(4)[0]);
    CHECK(int(panel.pixel(3, 39)[1]) == viewColour(5)[1]);
    CHECK(int(panel.pixel(3, 39)[2]) == viewColour(5)[2]);
    CHECK(int(panel.pixel(5, 39)[0]) == viewColour(5)[0]);
    CHECK(int(panel.pixel(5, 39)[1]) == viewColour(5)[1]);
    CHECK(int(panel.pixel(5, 39)[2]) == viewColour(0)[2]);

    // BGR panel: the leftmost subpixel is blue, so B comes from view 4 and R from the rightmost's view 5.
    Calibration bgr = calibration;
    bgr.bgr = true;
    const ImageRGBA8 swapped = interleave(quilt, layout, bgr);
    CHECK(int(swapped.pixel(3, 39)[2]) == viewColour(4)[2]);
    CHECK(int(swapped.pixel(3, 39)[1]) == viewColour(5)[1]);
    CHECK(int(swapped.pixel(3, 39)[0]) == viewColour(5)[0]);

    // Mirrored panel: t = −0.375, s = −1/300, c = 0.6:
    //   h = 0: (0.035 − 0.07875)·8 − 0.6 = −0.95 → frac 0.05 → 0.3 → view 0
    //   h = 1: −0.97667 → frac 0.02333 → 0.14 → view 0;  h = 2: −1.00333 → frac 0.99667 → 5.98 → view 5
    Calibration flipped = calibration;
    flipped.flipX = true;
    const shader::InterleavePush mirrored = interleaveConstants(layout, flipped);
    CHECK(interleaveView(mirrored, 3, 39, 0) == 0);
    CHECK(interleaveView(mirrored, 3, 39, 1) == 0);
    CHECK(interleaveView(mirrored, 3, 39, 2) == 5);
    const ImageRGBA8 mirroredPanel = interleave(quilt, layout, flipped);
    CHECK(int(mirroredPanel.pixel(3, 39)[0]) == viewColour(0)[0]);
    CHECK(int(mirroredPanel.pixel(3, 39)[2]) == viewColour(5)[2]);
}

TEST_CASE("a quilt of another aspect than the panel is letterboxed, not stretched", "[display][interleave]") {
    // Square tiles on a 2:1 panel: the view fills the height and the middle half of the width.
    const QuiltLayout layout = layoutForTiles(3, 2, 10, 10);
    const ImageRGBA8 panel = interleave(flatQuilt(layout), layout, handCalibration());
    for (int y = 0; y < 50; y += 7) {
        CHECK(int(panel.pixel(10, y)[1]) == 0);   // bar on the left
        CHECK(int(panel.pixel(90, y)[1]) == 0);   // and on the right
        CHECK(int(panel.pixel(50, y)[1]) >= 100); // the view in the middle
    }
}

TEST_CASE("the GPU interleave matches the CPU reference exactly for three calibrations",
          "[display][interleave][gpu]") {
    gpu::Context context(test::testContextOptions());
    GpuInterleave pass(context);
    struct Case {
        const char* name;
        QuiltLayout layout;
        Calibration calibration;
        bool shifted;
    };
    Calibration portrait = test::smallCalibration(96, 128);
    Calibration mirrored = test::smallCalibration(120, 80, true);
    mirrored.slope = 5.3;
    mirrored.center = -0.81;
    Calibration bgr = test::smallCalibration(100, 60, false, true);
    bgr.pitch *= 1.37;
    QuiltLayout padded = layoutForTiles(5, 3, 22, 13);
    padded.width += 3; // padding on the right and at the top
    padded.height += 2;
    padded.aspect = 1.0; // letterboxed onto the 5:3 panel
    const Case cases[] = {
        {"portrait-like", layoutForTiles(4, 3, 24, 32), portrait, false},
        {"mirrored", layoutForTiles(3, 3, 40, 27), mirrored, true},
        {"BGR, padded, letterboxed", padded, bgr, true},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        const ImageRGBA8 quilt = test::noiseQuilt(c.layout, 7);
        std::vector<float> shifts;
        if (c.shifted)
            for (int v = 0; v < c.layout.viewCount(); ++v)
                shifts.push_back(0.37f * float(v - c.layout.viewCount() / 2));
        const ImageRGBA8 cpu = interleave(quilt, c.layout, c.calibration, shifts);
        pass.setQuilt(quilt, c.layout);
        const ImageRGBA8 gpu = pass.interleave(c.calibration, shifts);
        REQUIRE(gpu.width == cpu.width);
        REQUIRE(gpu.height == cpu.height);
        int differing = 0;
        const int worst = maxDifference(cpu, gpu, &differing);
        INFO("differing channel values: " << differing << " of " << cpu.rgba.size());
        CHECK(worst == 0);
    }
    test::requireNoValidationErrors(context);
}

TEST_CASE("every view appears on the panel in proportion", "[display][interleave]") {
    // Over a whole panel the N views share the subpixels about equally (the lens phase is uniform).
    const QuiltLayout layout = layoutForTiles(4, 3, 24, 32);
    const Calibration calibration = test::smallCalibration(96, 128);
    const shader::InterleavePush pc = interleaveConstants(layout, calibration);
    std::vector<int> counts(12, 0);
    for (int y = 0; y < 128; ++y)
        for (int x = 0; x < 96; ++x)
            for (int h = 0; h < 3; ++h)
                ++counts[std::size_t(interleaveView(pc, x, y, h))];
    const double expected = 96.0 * 128.0 * 3.0 / 12.0;
    for (int count : counts)
        CHECK(std::abs(count - expected) < 0.1 * expected);
}
