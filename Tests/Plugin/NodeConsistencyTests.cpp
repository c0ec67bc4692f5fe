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
