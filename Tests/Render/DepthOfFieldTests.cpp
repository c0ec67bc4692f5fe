// The depth-of-field post-effect (Alg. 5): in-focus pixels untouched, defocused ones blurred, GPU = CPU.
#include "Gpu/GpuTestSupport.hpp"
#include "Render/BackendComparison.hpp"
#include "Render/CpuRenderer.hpp"
#include "Render/DepthOfFieldBlur.hpp"
#include "Render/GpuRenderer.hpp"
#include "RenderFixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lf;

namespace {

// A one-pixel checkerboard: the highest frequency, which any blur flattens.
ImageF checkerboard(int width, int height) {
    ImageF image(width, height, 4, 1.0f);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const float v = (x + y) % 2 == 0 ? 0.9f : 0.1f;
            for (int c = 0; c < 3; ++c) {
                image.at(x, y, c) = v;
            }
        }
    }
    return image;
}

// Disparity 0 on the left half, 2 on the right.
ImageF halfAndHalfMap(int width, int height) {
    ImageF map(width, height, 1);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            map.at(x, y) = x < width / 2 ? 0.0f : 2.0f;
        }
    }
    return map;
}

DepthOfField focusAtZero() {
    DepthOfField dof;
    dof.enabled = true;
    dof.focusDisparity = 0.0f;
    dof.range = 0.5f;
    dof.maxKernelRadius = 4;
    return dof;
}

} // namespace

TEST_CASE("depth of field leaves in-focus pixels exactly and blurs defocused ones", "[render][dof]") {
    const ImageF colour = checkerboard(32, 16);
    const ImageF map = halfAndHalfMap(32, 16);
    const DefocusKernel kernel = defocusKernel(focusAtZero(), FocusRange{-2.0f, 2.0f});
    CHECK(defocusTaps(kernel, 0.4f) == 0);
    CHECK(defocusTaps(kernel, 2.0f) == 4); // the largest defocus of the range gets the most taps
    CHECK(defocusTaps(kernel, -2.0f) == 4);

    const ImageF blurred = applyDepthOfField(colour, map, kernel);
    double spreadRight = 0.0;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 32; ++x) {
            for (int c = 0; c < 4; ++c) {
                if (x < 16 || c == 3) {
                    CHECK(blurred.at(x, y, c) == colour.at(x, y, c));
                }
            }
            if (x >= 20 && x < 28) {
                spreadRight = std::max(spreadRight, std::abs(double(blurred.at(x, y, 0)) - 0.5));
            }
        }
    }
    // The checkerboard swings 0.4 around 0.5; the blur keeps the mean and flattens the swing.
    CHECK(spreadRight < 0.1);
}

TEST_CASE("no blur when nothing lies outside the sharp band", "[render][dof]") {
    DepthOfField dof = focusAtZero();
    dof.range = 5.0f;
    const DefocusKernel kernel = defocusKernel(dof, FocusRange{-2.0f, 2.0f});
    const ImageF colour = checkerboard(8, 8);
    CHECK(applyDepthOfField(colour, halfAndHalfMap(8, 8), kernel).data == colour.data);
}

TEST_CASE("GPU depth of field matches the CPU reference", "[render][gpu][dof]") {
    gpu::Context context(test::testContextOptions());
    const LightField lightField = test::layeredLightField(40, 32);
    CpuRenderer cpu(lightField);
    GpuRenderer gpu(context, lightField);
    const NovelView at{1.3f, 0.6f};
    const DefocusKernel kernel = defocusKernel(focusAtZero(), FocusRange{-2.0f, 2.0f});

    ImageF map = halfAndHalfMap(40, 32);
    SECTION("full-resolution map") {}
    SECTION("half-resolution map") {
        map = halfAndHalfMap(20, 16);
    }
    const ImageF expected = applyDepthOfField(cpu.synthesise(at, map), map, kernel);
    const ImageF actual = gpu.synthesise(at, map, {}, kernel);
    // Synthesis differs by ~1/255 (lavapipe's fixed-point filter weights); the blur only averages that.
    CHECK(maxAbsDifference(actual, expected) < 2.5 / 255.0);
    // And the blur did something: the GPU result differs from the unblurred view on the defocused half.
    CHECK(maxAbsDifference(actual, gpu.synthesise(at, map)) > 0.02);
    test::requireNoValidationErrors(context);
}
