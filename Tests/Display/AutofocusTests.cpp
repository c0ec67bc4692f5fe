// Autofocus of the zero-parallax plane: on synthetic scenes with a known dominant plane both methods (thesis
// Alg. 10's edge energy on the interleaved image; our focus-map ghosting, Eq. 4.14) choose within one
// hypothesis step of it, through the real pipeline (the per-pixel CPU renderer makes the views).
#include "Display/Autofocus.hpp"
#include "Display/FocusPoint.hpp"
#include "Display/Interleave.hpp"
#include "DisplayFixtures.hpp"
#include "Render/CpuRenderer.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace lf;
using namespace lf::display;

TEST_CASE("both autofocus methods find a dominant plane within one hypothesis step", "[display][autofocus]") {
    struct Scene {
        float plane, background, extra;
    };
    const Scene scene = GENERATE(Scene{1.0f, -1.5f, 2.0f}, Scene{-0.5f, -1.75f, 1.5f});
    INFO("dominant plane at " << scene.plane);
    GridMetadata grid = test::smallGrid(5, 3, 96, 72);
    grid.focusRange = FocusRange{-2.5f, 2.5f};
    const LightField lightField = makeSyntheticLightField(
        test::dominantPlaneScene(96, 72, scene.plane, scene.background, scene.extra), grid);
    CpuRenderer renderer(lightField);
    const QuiltLayout layout = layoutForTiles(4, 3, 96, 72);
    FocusSettings settings;
    settings.hypotheses = 41;
    const DisplayViewSet views =
        renderDisplayViews(renderer, grid, layout.viewCount(), DisplayCameraSettings{}, settings);

    const std::vector<float> hypotheses = focusHypotheses(*grid.focusRange, 21); // step 0.25 px
    const float step = hypotheses[1] - hypotheses[0];
    const Calibration calibration = test::smallCalibration(192, 144);
    const ImageRGBA8 quilt = quiltAt(views, layout, TileFit::Letterbox, 0.0f);
    AutofocusContext context;
    context.views = &views;
    context.layout = layout;
    context.grid = grid;
    context.interleave = [&](std::span<const float> shifts) {
        return interleave(quilt, layout, calibration, shifts);
    };
    context.dog.radius = 4; // the thesis' 10 px on its 4K panel, scaled to this 192 px one
    context.dog.sigma2 = 4.0f;

    for (AutofocusMethod method :
         {AutofocusMethod::EdgeEnergy, AutofocusMethod::Ghost, AutofocusMethod::GhostCentre}) {
        const AutofocusResult result = autofocus(method, context, hypotheses);
        INFO(autofocusMethodName(method) << " chose " << result.choice.focus);
        CHECK(std::abs(result.choice.focus - scene.plane) <= step + 1e-4f);
        CHECK(result.choice.costs.size() == hypotheses.size());
        // Most of the view is on the plane, so at the chosen plane most texels show no visible ghost.
        CHECK(result.ghost.visibleFraction < 0.5f);
        CHECK(result.ghost.median < 1.0f);
    }
}

TEST_CASE("Alg. 10 discards low border energies up to the first value above the mean",
          "[display][autofocus]") {
    // Very low energies at both ends (extreme defocus flattens the image, thesis Fig. 4.27), the focus dip
    // in the middle.
    const std::vector<double> energies = {0.1, 0.2, 5.0, 4.0, 1.0, 3.0, 6.0, 0.5, 0.05};
    const auto [first, last] = trimmedBorders(energies);
    CHECK(first == 2);
    CHECK(last == 6);
    const std::vector<float> hypotheses = focusHypotheses(FocusRange{-4.0f, 4.0f}, 9);
    std::size_t call = 0;
    const FocusChoice choice = edgeEnergyFocus(hypotheses, [&](float) {
        // An image whose DoG energy grows with energies[call]: a checkerboard of that contrast.
        ImageRGBA8 image(16, 16);
        const double contrast = std::sqrt(energies[call++]) * 20.0;
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x)
                for (int c = 0; c < 3; ++c)
                    image.pixel(x, y)[c] = std::uint8_t(128 + ((x + y) % 2 ? contrast : -contrast));
        return image;
    });
    CHECK(choice.index == 4); // not the global minimum at either end
    CHECK(choice.focus == 0.0f);
    // A narrow range without defocus tails: the right end is below the mean only because it is the rising
    // branch of the dip; the thesis' trim alone would keep [0, 3] and choose 3.
    const std::vector<double> vShape = {8.0, 7.0, 6.0, 5.0, 4.0, 3.0, 2.0, 1.0, 2.0, 3.0, 4.0};
    CHECK(trimmedBorders(vShape) == std::pair<int, int>{0, 3});
    CHECK(edgeEnergyMinimum(vShape) == 7);
    CHECK(edgeEnergyMinimum(energies) == 4);
    const std::vector<double> flat = {1.0, 1.0, 1.0};
    CHECK(trimmedBorders(flat) == std::pair<int, int>{0, 2});
}

TEST_CASE("Eq. 4.14's ghost width in metres equals the disparity form", "[display][autofocus]") {
    GridMetadata grid = test::smallGrid(9, 9, 800, 450);
    grid.spacingX = 0.05;
    grid.fovX = 39.6 * std::numbers::pi / 180.0;
    const double fx = grid.focalLengthX();
    const double focal = 3.01; // the thesis' Crash scene: zero-parallax plane at 3.01 m
    const double depth = 2.823402;
    const double metric =
        grid.spacingX * (1.0 / focal - 1.0 / depth) / (2.0 * std::tan(grid.fovX / 2.0)) * 800.0;
    const float dFocal = float(grid.spacingX * fx / focal);
    const float dPoint = float(grid.spacingX * fx / depth);
    CHECK(ghostWidth(dPoint, dFocal, 1.0f) == Approx(std::abs(metric)).epsilon(1e-5));
}

TEST_CASE("the ghost method weighs the centre when asked", "[display][autofocus]") {
    // A centred disc at disparity 0.5 covering 45 % of the map, the rest at 2: unweighted the majority wins,
    // centre-weighted (σ = ¼ of the diagonal) the disc holds 62 % of the weight and wins.
    ImageF map(100, 100, 1, 2.0f);
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) {
            const double r = std::hypot(x + 0.5 - 50.0, y + 0.5 - 50.0);
            if (r < 38.0)
                map.at(x, y) = 0.5f;
        }
    const std::vector<float> hypotheses = focusHypotheses(FocusRange{-1.0f, 3.0f}, 17);
    GhostFocusOptions options;
    const FocusChoice plain = ghostFocus(map, hypotheses, 4.0f, options);
    CHECK(plain.focus == 2.0f);
    options.centreWeighted = true;
    const FocusChoice centred = ghostFocus(map, hypotheses, 4.0f, options);
    CHECK(centred.focus == 0.5f);
}

TEST_CASE("Alg. 12's focus point lies inside a concave focused region", "[display][autofocus]") {
    // An L-shaped focused region whose mean position lies outside it.
    ImageF map(40, 40, 1, -3.0f);
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x)
            if ((x < 8 && y < 36) || (y >= 28 && y < 36 && x < 36))
                map.at(x, y) = 1.0f + 0.01f * float(x % 3);
    const auto point = depthOfFieldFocusPoint(map, 1.0f, 0.25f);
    REQUIRE(point);
    CHECK(std::abs(map.at(point->x, point->y) - 1.0f) < 0.25f);
    CHECK(point->disparity == map.at(point->x, point->y));
    CHECK_FALSE(depthOfFieldFocusPoint(map, 10.0f, 0.25f));
}

TEST_CASE("the DoG energy matches a direct evaluation of its definition", "[display][autofocus]") {
    ImageRGBA8 image(23, 17);
    std::uint32_t state = 5;
    for (std::size_t i = 0; i < image.rgba.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        image.rgba[i] = std::uint8_t(state >> 24);
    }
    const DifferenceOfGaussians dog{3, 0.8f, 2.5f};
    // Direct: each Gaussian as a 2D sum over the clamped (2r+1)² window, normalised per axis.
    auto kernel = [&](float sigma) {
        std::vector<double> k(7);
        double sum = 0.0;
        for (int i = -3; i <= 3; ++i)
            sum += k[std::size_t(i + 3)] = std::exp(-double(i * i) / (2.0 * sigma * sigma));
        for (double& w : k)
            w /= sum;
        return k;
    };
    const std::vector<double> k1 = kernel(0.8f), k2 = kernel(2.5f);
    double energy = 0.0;
    for (int y = 0; y < 17; ++y)
        for (int x = 0; x < 23; ++x)
            for (int c = 0; c < 3; ++c) {
                double a = 0.0, b = 0.0;
                for (int dy = -3; dy <= 3; ++dy)
                    for (int dx = -3; dx <= 3; ++dx) {
                        const double v =
                            image.pixel(std::clamp(x + dx, 0, 22), std::clamp(y + dy, 0, 16))[c] / 255.0;
                        a += k1[std::size_t(dx + 3)] * k1[std::size_t(dy + 3)] * v;
                        b += k2[std::size_t(dx + 3)] * k2[std::size_t(dy + 3)] * v;
                    }
                energy += (a - b) * (a - b);
            }
    CHECK(differenceOfGaussiansEnergy(image, dog) == Approx(energy / (23.0 * 17.0 * 3.0)).epsilon(1e-4));
    ImageRGBA8 flat(8, 8);
    CHECK(differenceOfGaussiansEnergy(flat) == Approx(0.0).margin(1e-12));
}
