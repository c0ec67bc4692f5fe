// View level of detail (issue 12 item 3): the views' mip levels made on the GPU at upload equal the CPU
// reference's down-sampling level by level; sampling it changes nothing where a view texel covers a target
// pixel or more, and where the proxy is minified it brings the frame closer to a supersampled reference than
// level 0 does; a streamed asset with the chain renders exactly as a resident one; memory is reported.
#include "NodeFixtures.hpp"

#include "Core/Metrics.hpp"
#include "Gpu/Transfer.hpp"
#include "Render/CpuSampling.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

namespace lf::test {
namespace {

std::shared_ptr<node::NodeAsset> makeAsset(node::LightFieldNode& node, const LightField& lightField,
                                           bool levelOfDetail, int residentViews = 0) {
    node::LightFieldSource source(lightField);
    node::AssetOptions options;
    options.levelOfDetail = levelOfDetail;
    options.residentViews = residentViews;
    if (residentViews > 0)
        return node.createAsset(std::make_shared<node::LightFieldSource>(lightField), options);
    return node.createAsset(source, options);
}

node::RunnerFrame renderOne(node::HostlessRunner& runner, node::LightFieldNode& node,
                            const std::shared_ptr<node::NodeAsset>& asset, const node::Camera& camera) {
    node::InstanceDesc desc;
    desc.asset = asset;
    const node::InstanceId id = node.createInstance(desc);
    const node::RunnerView view{camera, {}};
    node::RunnerFrame frame = runner.render(node, std::span(&view, 1));
    node.destroyInstance(id, 0);
    return frame;
}

// The window seen from `distance` m in front of the plane with the capture's field of view.
node::Camera backedOff(float distance) {
    return {glm::lookAt(glm::vec3(0.0f, 0.0f, distance), glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0, 1, 0)),
            node::perspective(0.8f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
}

// The mean of factor x factor blocks (a supersampled frame brought to the target's size).
ImageF boxDown(const ImageF& image, int factor) {
    ImageF result(image.width / factor, image.height / factor, image.channels);
    for (int y = 0; y < result.height; ++y)
        for (int x = 0; x < result.width; ++x)
            for (int c = 0; c < image.channels; ++c) {
                float sum = 0.0f;
                for (int j = 0; j < factor; ++j)
                    for (int i = 0; i < factor; ++i)
                        sum += image.at(x * factor + i, y * factor + j, c);
                result.at(x, y, c) = sum / float(factor * factor);
            }
    return result;
}

// Whether every subsample of each factor x factor block shows the light field (a depth was written).
std::vector<bool> fullyCovered(const ImageF& depth, int factor) {
    const int width = depth.width / factor;
    std::vector<bool> covered(std::size_t(width * (depth.height / factor)), true);
    for (int y = 0; y < depth.height; ++y)
        for (int x = 0; x < depth.width; ++x)
            if (depth.at(x, y) >= 1.0f)
                covered[std::size_t((y / factor) * width + x / factor)] = false;
    return covered;
}

// The window rendered at 4x the 64 px target (256 px, level 0, one ray a pixel) and averaged to 64 px, with
// the pixels whose every subsample shows the light field.
std::pair<ImageF, std::vector<bool>> supersampledReference(const LightField& lightField,
                                                           const node::Camera& camera) {
    node::HostlessRunner large(runnerOptions(256));
    auto referenceNode = makeNode(large);
    const node::RunnerFrame frame =
        renderOne(large, *referenceNode, makeAsset(*referenceNode, lightField, false), camera);
    requireCleanValidation(large, *referenceNode);
    return {boxDown(frame.colour, 4), fullyCovered(frame.depth, 4)};
}

// PSNR over the covered pixels.
double coveredPsnr(const ImageF& a, const ImageF& b, const std::vector<bool>& mask, int& covered) {
    double squared = 0.0;
    covered = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            if (!mask[std::size_t(y * a.width + x)])
                continue;
            ++covered;
            for (int c = 0; c < 3; ++c)
                squared += std::pow(double(a.at(x, y, c)) - double(b.at(x, y, c)), 2.0);
        }
    return 10.0 * std::log10(1.0 / std::max(squared / std::max(3 * covered, 1), 1e-12));
}

} // namespace

TEST_CASE("The views' level chain is made on the GPU as the CPU reference down-samples", "[node][gpu][lod]") {
    node::HostlessRunner runner(runnerOptions(64));
    auto node = makeNode(runner);
    GridMetadata grid = nodeGrid(64);
    grid.height = 48; // levels of 32 x 24 .. 4 x 3
    const LightField lightField = makeSyntheticLightField(layeredScene(64, 48), grid);
    auto asset = makeAsset(*node, lightField, true);
    const int view = 4;
    CpuView expected(lightField.views[std::size_t(view)]);
    auto& views = const_cast<gpu::Image&>(asset->views());
    REQUIRE(views.mipLevels() == std::uint32_t(node::ViewLevels::kLevels));
    for (int level = 1; level < node::ViewLevels::kLevels; ++level) {
        expected = downsampled(expected);
        // Reading back leaves the image as it was (Gpu/Transfer.hpp).
        const ImageF gpuLevel =
            gpu::readbackFloat(node->context(), views, std::uint32_t(view), std::uint32_t(level));
        REQUIRE(gpuLevel.width == expected.width());
        REQUIRE(gpuLevel.height == expected.height());
        float worst = 0.0f;
        for (int y = 0; y < expected.height(); ++y)
            for (int x = 0; x < expected.width(); ++x)
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(gpuLevel.at(x, y, c) - expected.texel(x, y)[c]));
        INFO("level " << level);
        // RGBA8 rounding of each level, made from the rounded level above: up to half a step per level.
        CHECK(worst <= float(level) * 0.5f / 255.0f + 1e-4f);
    }
    const node::AssetMemory with = asset->memory();
    const node::AssetMemory without = makeAsset(*node, lightField, false)->memory();
    CHECK(without.viewLevels == 0);
    // Levels 1..4 of 64 x 48: 32 x 24 + 16 x 12 + 8 x 6 + 4 x 3 texels of 4 bytes per view.
    CHECK(with.viewLevels == 9u * (32 * 24 + 16 * 12 + 8 * 6 + 4 * 3) * 4);
    CHECK(with.total() == without.total() + with.viewLevels);
    requireCleanValidation(runner, *node);
}

TEST_CASE("Level of detail changes nothing where view texels cover the target's pixels", "[node][gpu][lod]") {
    node::HostlessRunner runner(runnerOptions(64));
    auto node = makeNode(runner);
    const GridMetadata grid = nodeGrid(64);
    const LightField lightField = makeSyntheticLightField(layeredScene(64, 64), grid);
    auto plain = makeAsset(*node, lightField, false);
    auto chained = makeAsset(*node, lightField, true);
    // The capture camera: one view texel per target pixel (footprint 1, level 0).
    const node::Camera capture =
        node::captureCamera(grid, 0.5f, 0.5f, 0.05f, 50.0f, node::DepthConvention::Standard);
    const node::RunnerFrame a = renderOne(runner, *node, plain, capture);
    const node::RunnerFrame b = renderOne(runner, *node, chained, capture);
    CHECK(psnr(a.colour, b.colour) >= 60.0);
    requireCleanValidation(runner, *node);
}

TEST_CASE("Level of detail brings a minified window closer to a supersampled reference", "[node][gpu][lod]") {
    // 128 px views seen on a 64 px target from 1 m: 2.5 .. 3.3 view texels per target pixel (levels 1.3 ..
    // 1.7). The reference is the same window rendered at 4x the resolution (under one view texel per pixel:
    // level 0 everywhere) and averaged. One ray a pixel: with the default four, the footprint filters about
    // as much without the chain as with it (51.72 / 51.72 dB here; the next test).
    const LightField lightField = makeSyntheticLightField(layeredScene(128, 128), nodeGrid(128));
    const node::Camera camera = backedOff(1.0f);
    node::HostlessRunner small(runnerOptions(64));
    node::NodeSettings oneRay;
    oneRay.footprintSamples = 1;
    auto node = makeNode(small, oneRay);
    const node::RunnerFrame off = renderOne(small, *node, makeAsset(*node, lightField, false), camera);
    const node::RunnerFrame on = renderOne(small, *node, makeAsset(*node, lightField, true), camera);
    requireCleanValidation(small, *node);
    const auto [reference, mask] = supersampledReference(lightField, camera);
    int covered = 0;
    const double psnrOff = coveredPsnr(off.colour, reference, mask, covered);
    const double psnrOn = coveredPsnr(on.colour, reference, mask, covered);
    INFO("covered " << covered << " px: level 0 " << psnrOff << " dB, with levels " << psnrOn << " dB");
    REQUIRE(covered >= 50);
    CHECK(psnrOn > psnrOff + 1.0);
}

// Footprint samples (docs/node.md "Footprint samples", issue 11): four rays a pixel at its focus filter what
// one ray point-samples, so the minified window above comes closer to the supersampled reference, with the
// level chain off (a box over the pixel alone) and on (each ray at half the pixel's footprint).
TEST_CASE("Footprint samples bring a minified window closer to a supersampled reference",
          "[node][gpu][lod]") {
    const LightField lightField = makeSyntheticLightField(layeredScene(128, 128), nodeGrid(128));
    const node::Camera camera = backedOff(1.0f);
    node::HostlessRunner small(runnerOptions(64));
    auto node = makeNode(small);
    node::NodeSettings settings = node->settings();
    const auto render = [&](bool levelOfDetail, int samples) {
        settings.footprintSamples = samples;
        node->setSettings(settings);
        return renderOne(small, *node, makeAsset(*node, lightField, levelOfDetail), camera);
    };
    const node::RunnerFrame one = render(false, 1);
    const node::RunnerFrame four = render(false, 4);
    const node::RunnerFrame oneLevels = render(true, 1);
    const node::RunnerFrame fourLevels = render(true, 4);
    const node::RunnerFrame sixteen = render(false, 16);
    const node::RunnerFrame sixteenLevels = render(true, 16);
    requireCleanValidation(small, *node);
    const auto [reference, mask] = supersampledReference(lightField, camera);
    int covered = 0;
    const double psnrOne = coveredPsnr(one.colour, reference, mask, covered);
    const double psnrFour = coveredPsnr(four.colour, reference, mask, covered);
    const double psnrOneLevels = coveredPsnr(oneLevels.colour, reference, mask, covered);
    const double psnrFourLevels = coveredPsnr(fourLevels.colour, reference, mask, covered);
    const double psnrSixteen = coveredPsnr(sixteen.colour, reference, mask, covered);
    const double psnrSixteenLevels = coveredPsnr(sixteenLevels.colour, reference, mask, covered);
    INFO("covered " << covered << " px: one ray " << psnrOne << " dB, four " << psnrFour << " dB, sixteen "
                    << psnrSixteen << " dB; with levels one " << psnrOneLevels << " dB, four "
                    << psnrFourLevels << " dB, sixteen " << psnrSixteenLevels << " dB");
    REQUIRE(covered >= 50);
    CHECK(psnrFour > psnrOne + 1.0);
    CHECK(psnrFourLevels > psnrOneLevels);
    // The reference is a 4 x 4 box over each pixel: 16 rays (all of them wherever the pixel has an edge)
    // come closer to it than 4.
    CHECK(psnrSixteen > psnrFour);
    CHECK(psnrSixteenLevels > psnrFourLevels);
    // Only 1, 4 and 16 rays a pixel are drawn.
    settings.footprintSamples = 2;
    CHECK_THROWS_WITH(node->setSettings(settings),
                      Catch::Matchers::Contains("footprintSamples must be 1, 4 or 16"));
}

TEST_CASE("A streamed asset with the level chain renders as a resident one", "[node][gpu][lod]") {
    node::HostlessRunner runner(runnerOptions(64));
    auto node = makeNode(runner);
    const GridMetadata grid = nodeGrid(128);
    const LightField lightField = makeSyntheticLightField(layeredScene(128, 128), grid);
    auto resident = makeAsset(*node, lightField, true);
    auto streamed = makeAsset(*node, lightField, true, 4);
    REQUIRE(streamed->streaming());
    for (const node::Camera& camera :
         {node::captureCamera(grid, 0.5f, 0.5f, 0.05f, 50.0f, node::DepthConvention::Standard),
          node::captureCamera(grid, 1.5f, 1.5f, 0.05f, 50.0f, node::DepthConvention::Standard),
          backedOff(1.0f)}) {
        const node::RunnerFrame a = renderOne(runner, *node, resident, camera);
        const node::RunnerFrame b = renderOne(runner, *node, streamed, camera);
        CHECK(a.colour.data == b.colour.data);
    }
    requireCleanValidation(runner, *node);
}

} // namespace lf::test
