// Must-show 1: a window proxy seen by a host camera on the camera plane, with the capture orientation and
// field of view, reproduces the renderer's novel view at that grid position (PSNR >= 50 dB).
#include "Core/Metrics.hpp"
#include "NodeFixtures.hpp"
#include "Render/GpuRenderer.hpp"

#include <catch2/catch.hpp>

namespace lf::test {
TEST_CASE("A window seen by the capture camera reproduces lightfield render", "[node][gpu]") {
    const GridMetadata grid = nodeGrid(64);
    const LightField lightField = makeSyntheticLightField(layeredScene(64, 64), grid);
    node::HostlessRunner runner(runnerOptions(64));
    auto node = makeNode(runner);
    node::LightFieldSource source(lightField);
    node::InstanceDesc instance;
    instance.asset = node->createAsset(source);
    node->createInstance(instance);

    GpuRenderer renderer(runner.context(), lightField);
    FocusSettings settings = node->settings().focus;
    settings.range = *grid.focusRange;

    for (const auto& [column, row] : {std::pair{0.5f, 1.25f}, std::pair{1.3f, 0.7f}, std::pair{1.0f, 1.0f}}) {
        const node::Camera camera =
            node::captureCamera(grid, column, row, 0.05f, 100.0f, node::DepthConvention::Standard);
        const node::RunnerView view{camera, {}};
        const node::RunnerFrame frame = runner.render(*node, std::span(&view, 1));
        const RenderResult reference = renderer.render({column, row}, settings);
        const double p = psnr(frame.colour, reference.colour);
        INFO("grid position (" << column << ", " << row << "): PSNR " << p << " dB");
        CHECK(p >= 50.0);
    }
    // The comparison can fail: the same window seen from another grid position differs clearly.
    const node::RunnerView elsewhere{
        node::captureCamera(grid, 0.5f, 1.25f, 0.05f, 100.0f, node::DepthConvention::Standard), {}};
    const double control = psnr(runner.render(*node, std::span(&elsewhere, 1)).colour,
                                renderer.render({1.3f, 0.7f}, settings).colour);
    INFO("control PSNR " << control << " dB");
    CHECK(control < 40.0);
    requireCleanValidation(runner, *node);
}

} // namespace lf::test

namespace lf::test {

// At a cell centre the precomputed map is the renderer's own map there, so on the plane the precomputed
// and hybrid modes reproduce the render too; between cell centres they reproject it.
TEST_CASE("Precomputed and hybrid modes reproduce lightfield render at a cell centre", "[node][gpu]") {
    const GridMetadata grid = nodeGrid(64);
    const LightField lightField = makeSyntheticLightField(layeredScene(64, 64), grid);
    node::HostlessRunner runner(runnerOptions(64));
    auto node = makeNode(runner);
    node::LightFieldSource source(lightField);
    node::AssetOptions options;
    options.computeCellMaps = true;
    const auto asset = node->createAsset(source, options);
    const auto focus = GENERATE(node::FocusMode::Precomputed, node::FocusMode::Hybrid);
    node::InstanceDesc instance;
    instance.asset = asset;
    instance.focus = focus;
    node->createInstance(instance);

    GpuRenderer renderer(runner.context(), lightField);
    FocusSettings settings = node->settings().focus;
    settings.range = *grid.focusRange;
    const node::RunnerView view{
        node::captureCamera(grid, 1.5f, 0.5f, 0.05f, 100.0f, node::DepthConvention::Standard), {}};
    const double p = psnr(runner.render(*node, std::span(&view, 1)).colour,
                          renderer.render({1.5f, 0.5f}, settings).colour);
    INFO("focus mode " << int(focus) << ": PSNR " << p << " dB");
    CHECK(p >= 50.0);
    // Between cell centres the reprojected maps still give a close view.
    const node::RunnerView between{
        node::captureCamera(grid, 1.2f, 0.8f, 0.05f, 100.0f, node::DepthConvention::Standard), {}};
    const double q = psnr(runner.render(*node, std::span(&between, 1)).colour,
                          renderer.render({1.2f, 0.8f}, settings).colour);
    INFO("between cell centres: PSNR " << q << " dB");
    CHECK(q >= 30.0);
    requireCleanValidation(runner, *node);
}

} // namespace lf::test
