// The installed C++ API on a cooked asset: the node draws a frame from the .lfa (views streamed through its
// view cache, the stored focus maps in precomputed mode) on the hostless runner, and the cooker's decoder
// with the CPU renderer gives the reference. Usage: consumer ASSET.lfa. Exits non-zero when the frame is
// implausible or the device reported a validation message.
#include <lightfield/Cook/LfaLightField.hpp>
#include <lightfield/Core/Metrics.hpp>
#include <lightfield/Node/CameraMath.hpp>
#include <lightfield/Node/LfaAssetSource.hpp>
#include <lightfield/Render/CpuRenderer.hpp>
#include <lightfield/Runner/HostlessRunner.hpp>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer ASSET.lfa\n");
        return 2;
    }
    try {
        using namespace lf;
        const LightField decoded = cook::decodeLightField(lfa::Reader::open(argv[1]));
        GridMetadata grid = decoded.grid;
        grid.fovX = 0.8;
        grid.spacingX = grid.spacingY = 0.1;
        grid.d0 = 3.0;

        node::RunnerOptions options;
        options.context.validation = true;
        options.width = std::uint32_t(grid.width);
        options.height = std::uint32_t(grid.height);
        options.colourFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
        node::HostlessRunner runner(options);
        node::LightFieldNode node(runner.hostVulkan());
        node.compile(runner.compileDesc());
        node::InstanceDesc instance;
        // A synthetic grid has no camera: give it one the node can place (d + d0 > 0 over its range).
        LoadOptions camera;
        camera.fovX = 0.8;
        camera.spacingX = camera.spacingY = 0.1;
        camera.d0 = 3.0;
        instance.asset = node.createAsset(std::make_shared<node::LfaAssetSource>(argv[1], camera));
        instance.focus = node::FocusMode::Precomputed;
        node.createInstance(instance);

        // At a grid view's own position every focus gives that view: the frame is the decoded view.
        const node::RunnerView atView{
            node::captureCamera(grid, 1.0f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard), {}};
        const node::RunnerFrame frame = runner.render(node, std::span(&atView, 1));
        const double viewPsnr = psnr(frame.colour, toFloat(decoded.views[std::size_t(grid.columns + 1)]));
        // Between views, against the CPU renderer on the decoded views.
        const node::RunnerView between{
            node::captureCamera(grid, 1.5f, 1.5f, 0.05f, 50.0f, node::DepthConvention::Standard), {}};
        const node::RunnerFrame novel = runner.render(node, std::span(&between, 1));
        const ImageF reference = CpuRenderer(decoded).render({1.5f, 1.5f}, FocusSettings{}).colour;
        const double novelPsnr = psnr(novel.colour, reference);
        const auto messages = runner.context().validationErrorCount() +
                              runner.context().validationWarningCount() +
                              node.context().validationErrorCount() + node.context().validationWarningCount();
        std::printf("consumer (C++): %d x %d asset; node at view 1,1: %.2f dB against the decoded view; at "
                    "1.5,1.5: %.2f dB against the CPU renderer; %llu validation messages\n",
                    grid.columns, grid.rows, viewPsnr, novelPsnr, (unsigned long long)messages);
        return viewPsnr > 40.0 && novelPsnr > 30.0 && messages == 0 ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "consumer: %s\n", error.what());
        return 1;
    }
}
