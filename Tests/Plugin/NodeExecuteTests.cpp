// The node's contract: reflection before and after compile, stereo and many instances in one execute,
// deferred destruction on the host's frame numbers, and bad input refused with lf::Error.
#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

namespace lf::test {
namespace {

using Catch::Matchers::Contains;

node::Camera lookAt(glm::vec3 eye, glm::vec3 target) {
    return {glm::lookAt(eye, target, glm::vec3(0.0f, 1.0f, 0.0f)),
            node::perspective(0.9f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
}

// Pixels of `a` inside the rectangle that differ from `b` (same rectangle).
int differing(const ImageF& a, const ImageF& b, int x0, int x1) {
    int count = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = x0; x < x1; ++x)
            for (int c = 0; c < 4; ++c)
                count += a.data[(std::size_t(y) * a.width + x) * 4 + c] !=
                         b.data[(std::size_t(y) * b.width + x) * 4 + c];
    return count;
}

int drawn(const ImageF& depth) {
    int count = 0;
    for (float value : depth.data)
        count += value < 1.0f ? 1 : 0;
    return count;
}

} // namespace

TEST_CASE("reflect declares the targets and cameras, with formats once compiled", "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(32, VK_FORMAT_R8G8B8A8_UNORM));
    node::LightFieldNode node(runner.hostVulkan(), testContextOptions().log);
    const auto before = node.reflect();
    REQUIRE(before.size() == 3);
    CHECK(before[0].name == "colour");
    CHECK(before[0].format == VK_FORMAT_UNDEFINED);
    CHECK(before[0].layout == VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
    CHECK(before[1].kind == node::ResourceKind::DepthTarget);
    CHECK(before[1].access == node::ResourceAccess::ReadWrite);
    CHECK(before[2].kind == node::ResourceKind::CameraData);
    CHECK(before[2].maxCount == node::kMaxCameras); // a stereo pair or a quilt's views
    node.compile(runner.compileDesc());
    const auto after = node.reflect();
    CHECK(after[0].format == VK_FORMAT_R8G8B8A8_UNORM);
    CHECK(after[1].format == VK_FORMAT_D32_SFLOAT);
    requireCleanValidation(runner, node);
}

TEST_CASE("Stereo: two cameras in one execute draw what each draws alone", "[node][gpu]") {
    node::RunnerOptions options = runnerOptions(64, VK_FORMAT_R8G8B8A8_UNORM);
    options.width = 128;
    node::HostlessRunner runner(options);
    auto node = makeNode(runner);
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(64, 64), nodeGrid(64)));
    node::InstanceDesc instance;
    instance.asset = node->createAsset(source);
    node->createInstance(instance);
    const node::RunnerView left{lookAt({-0.03f, 0.0f, 0.2f}, {0.0f, 0.0f, -2.0f}), {{0, 0}, {64, 64}}};
    const node::RunnerView right{lookAt({0.03f, 0.0f, 0.2f}, {0.0f, 0.0f, -2.0f}), {{64, 0}, {64, 64}}};
    const node::RunnerView both[] = {left, right};
    const node::RunnerFrame stereo = runner.render(*node, both);
    const node::RunnerFrame leftOnly = runner.render(*node, std::span(&left, 1));
    const node::RunnerFrame rightOnly = runner.render(*node, std::span(&right, 1));
    CHECK(drawn(stereo.depth) > 64 * 64);
    CHECK(differing(stereo.colour, leftOnly.colour, 0, 64) == 0);
    CHECK(differing(stereo.colour, rightOnly.colour, 64, 128) == 0);
    CHECK(differing(leftOnly.colour, rightOnly.colour, 0, 64) > 0); // the right eye drew nothing on the left
    requireCleanValidation(runner, *node);
}

TEST_CASE("Many assets and instances in one execute; instances share their asset", "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(64, VK_FORMAT_R8G8B8A8_UNORM));
    auto node = makeNode(runner);
    const GridMetadata grid = nodeGrid(32);
    node::LightFieldSource layered(makeSyntheticLightField(layeredScene(32, 32), grid));
    node::LightFieldSource plane(makeSyntheticLightField(planeScene(0.8f, 5), grid));
    const auto a = node->createAsset(layered);
    const auto b = node->createAsset(plane);
    const node::RunnerView view{lookAt({0.0f, 0.0f, 0.6f}, {0.0f, 0.0f, -2.0f}), {}};

    // Three windows side by side: two of asset a, one of asset b.
    std::vector<node::InstanceDesc> descs(3);
    for (int i = 0; i < 3; ++i) {
        descs[std::size_t(i)].asset = i == 2 ? b : a;
        descs[std::size_t(i)].model =
            glm::translate(glm::mat4(1.0f), glm::vec3(0.25f * float(i - 1), 0.0f, 0.0f));
    }
    std::vector<node::RunnerFrame> alone;
    for (const node::InstanceDesc& desc : descs) {
        const node::InstanceId id = node->createInstance(desc);
        alone.push_back(runner.render(*node, std::span(&view, 1)));
        node->destroyInstance(id, runner.frame());
    }
    std::vector<node::InstanceId> ids;
    for (const node::InstanceDesc& desc : descs)
        ids.push_back(node->createInstance(desc));
    const node::RunnerFrame together = runner.render(*node, std::span(&view, 1));
    int drawnAlone = 0;
    for (const node::RunnerFrame& frame : alone)
        drawnAlone += drawn(frame.depth);
    CHECK(drawnAlone > 0);
    CHECK(drawn(together.depth) == drawnAlone); // the windows do not overlap
    for (std::size_t i = 0; i < alone.size(); ++i) {
        for (std::size_t p = 0; p < together.depth.data.size(); ++p) {
            if (alone[i].depth.data[p] < 1.0f) {
                CHECK(together.depth.data[p] == alone[i].depth.data[p]);
                CHECK(together.colour.data[p * 4 + 1] == alone[i].colour.data[p * 4 + 1]);
            }
        }
    }
    // One copy of the asset's data however many instances show it; each instance has its own focus maps (two,
    // and the pyramid scan's half-resolution one).
    CHECK(a.use_count() >= 3);
    CHECK(node->instanceMemory(ids[0]).total() == node->instanceMemory(ids[1]).total());
    CHECK(node->instanceMemory(ids[0]).total() == (2u * 64u * 64u + 32u * 32u) * sizeof(float));
    requireCleanValidation(runner, *node);
}

TEST_CASE("Destruction waits for the host's completed frame", "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(32, VK_FORMAT_R8G8B8A8_UNORM));
    auto node = makeNode(runner);
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(32, 32), nodeGrid(32)));
    node::InstanceDesc desc;
    desc.asset = node->createAsset(source);
    std::weak_ptr<const node::NodeAsset> asset = desc.asset;
    const node::InstanceId id = node->createInstance(desc);
    const node::RunnerView view{
        node::captureCamera(nodeGrid(32), 1.0f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard), {}};
    runner.render(*node, std::span(&view, 1));
    desc.asset.reset();
    // Retired at the next frame the host will record: nothing may go before that frame completes.
    node->destroyInstance(id, runner.frame() + 1);
    CHECK(node->instanceCount() == 0);
    CHECK(node->pendingDestructions() ==
          1); // the instance (the frame's own objects are recycled, not destroyed)
    CHECK_FALSE(asset.expired());
    runner.render(*node, std::span(&view, 1)); // completed = the previous frame: the instance stays
    CHECK_FALSE(asset.expired());
    runner.render(*node, std::span(&view, 1)); // now it has completed
    CHECK(asset.expired());
    CHECK(node->pendingDestructions() == 0);
    requireCleanValidation(runner, *node);
}

TEST_CASE("The node refuses bad input with a message", "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(32, VK_FORMAT_R8G8B8A8_UNORM));
    node::LightFieldNode node(runner.hostVulkan(), testContextOptions().log);
    node::ExecuteContext context;
    CHECK_THROWS_WITH(node.execute(context), Contains("not compiled"));
    node.compile(runner.compileDesc());
    CHECK_THROWS_WITH(node.execute(context), Contains("no command buffer"));
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(32, 32), nodeGrid(32)));
    node::InstanceDesc desc;
    desc.asset = node.createAsset(source);
    desc.focus = node::FocusMode::Precomputed;
    CHECK_THROWS_WITH(node.createInstance(desc), Contains("needs an asset with cell focus maps"));
    desc.focus = node::FocusMode::Live;
    desc.mapScale = 0.0f;
    CHECK_THROWS_WITH(node.createInstance(desc), Contains("mapScale"));
    GridMetadata noFov = nodeGrid(32);
    noFov.fovX = 0.0;
    node::LightFieldSource blind(makeSyntheticLightField(layeredScene(32, 32), noFov), "blind grid");
    CHECK_THROWS_WITH(node.createAsset(blind),
                      Contains("blind grid: the node needs the capture field of view"));
    GridMetadata atInfinity = nodeGrid(32);
    atInfinity.d0 = 0.0; // the range's negative disparities would lie beyond infinity
    node::LightFieldSource far(makeSyntheticLightField(layeredScene(32, 32), atInfinity), "far grid");
    CHECK_THROWS_WITH(node.createAsset(far), Contains("beyond infinity"));
    CHECK_THROWS_WITH(node.updateInstance(42, desc), Contains("no instance 42"));
    requireCleanValidation(runner, node);
}

} // namespace lf::test

namespace lf::test {

TEST_CASE("Edges: rays outside the grid clamp or fade, samples leaving a view clamp or fade", "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(64, VK_FORMAT_R32G32B32A32_SFLOAT));
    auto node = makeNode(runner);
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(32, 32), nodeGrid(32)));
    const auto asset = node->createAsset(source);
    // From 0.6 m in front, with a wide view: the window and a margin of one cell around it.
    const node::RunnerView view{
        {glm::lookAt(glm::vec3(0.0f, 0.0f, 0.6f), glm::vec3(0.0f, 0.0f, -2.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
         node::perspective(1.0f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)},
        {}};
    const auto frameWith = [&](node::EdgeOptions edges) {
        node::InstanceDesc desc;
        desc.asset = asset;
        desc.edges = edges;
        const node::InstanceId id = node->createInstance(desc);
        node::RunnerFrame frame = runner.render(*node, std::span(&view, 1));
        node->destroyInstance(id, runner.frame());
        return frame;
    };
    const auto brightness = [](const ImageF& image) {
        double sum = 0.0;
        for (std::size_t i = 0; i < image.data.size(); i += 4)
            sum += image.data[i] + image.data[i + 1] + image.data[i + 2];
        return sum;
    };
    const node::RunnerFrame grid = frameWith({0.0f, 0.0f, 0.0f});
    const node::RunnerFrame clamped = frameWith({1.0f, 0.0f, 0.0f});
    const node::RunnerFrame faded = frameWith({1.0f, 1.0f, 0.0f});
    const node::RunnerFrame viewFaded = frameWith({1.0f, 0.0f, 8.0f});
    CHECK(drawn(clamped.depth) > drawn(grid.depth)); // the margin shows the nearest views
    CHECK(drawn(faded.depth) <= drawn(clamped.depth));
    CHECK(drawn(faded.depth) > drawn(grid.depth));
    CHECK(brightness(faded.colour) < brightness(clamped.colour)); // the margin fades to the clear colour
    CHECK(brightness(faded.colour) > brightness(grid.colour));
    CHECK(brightness(viewFaded.colour) < brightness(clamped.colour)); // samples leaving the views fade
    requireCleanValidation(runner, *node);
}

TEST_CASE("Focus options without a meaning per ray are refused with where to set them", "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(32, VK_FORMAT_R8G8B8A8_UNORM));
    node::LightFieldNode node(runner.hostVulkan(), testContextOptions().log);
    const auto refused = [&](auto change, const char* message) {
        node::NodeSettings settings;
        change(settings.focus);
        CHECK_THROWS_WITH(node.setSettings(settings), Contains(message));
    };
    refused([](FocusSettings& f) { f.method = FocusMethod::Global; }, "method global");
    refused([](FocusSettings& f) { f.dispersionViews = 16; }, "4 nearest views");
    refused([](FocusSettings& f) { f.depthOfField.enabled = true; }, "depth of field");
    refused([](FocusSettings& f) { f.mapDivisor = 2; }, "InstanceDesc::mapScale");
    refused([](FocusSettings& f) { f.range = FocusRange{-1.0f, 1.0f}; }, "AssetOptions::range");
    node::NodeSettings settings;
    settings.hybridSteps = 0;
    CHECK_THROWS_WITH(node.setSettings(settings), Contains("hybridSteps must be 1..16"));
    // Every scan, metric, colour distance, edge mode and filter is accepted.
    settings = {};
    settings.focus.scan = ScanMethod::GradientDescent;
    settings.focus.dispersion = DispersionMetric::MeanAbsoluteDifference;
    settings.focus.colourDistance = ColourDistance::WeightedYuv;
    settings.focus.edges = EdgeSampling::Alternate;
    settings.focus.filters = {MapFilter::Kuwahara, MapFilter::SymmetricNearestNeighbour};
    CHECK_NOTHROW(node.setSettings(settings));
    requireCleanValidation(runner, node);
}

} // namespace lf::test

namespace lf::test {

TEST_CASE("A camera inside the box sees the content around it; a window seen from behind shows nothing",
          "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(48, VK_FORMAT_R8G8B8A8_UNORM));
    auto node = makeNode(runner);
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(32, 32), nodeGrid(32)));
    node::InstanceDesc desc;
    desc.asset = node->createAsset(source);
    desc.proxy = node::ProxyKind::Box;
    const node::InstanceId box = node->createInstance(desc);
    const node::RunnerView inside{lookAt({0.0f, 0.0f, -0.5f}, {0.0f, 0.0f, -3.0f}), {}};
    CHECK(drawn(runner.render(*node, std::span(&inside, 1)).depth) > 48 * 48 / 2);
    node->destroyInstance(box, runner.frame());
    desc.proxy = node::ProxyKind::Window;
    node->createInstance(desc);
    const node::RunnerView behind{lookAt({0.0f, 0.0f, -1.0f}, {0.0f, 0.0f, 1.0f}), {}};
    CHECK(drawn(runner.render(*node, std::span(&behind, 1)).depth) == 0);
    requireCleanValidation(runner, *node);
}

} // namespace lf::test
