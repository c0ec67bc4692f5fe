// N cameras in one execute (issue 14 item 4): the views of a multi-view display, each a viewport (tile) of
// one quilt-sized target, draw exactly what each camera draws alone in a tile-sized target; they share the
// asset's views and each has its own focus maps.
#include "Display/DisplayRig.hpp"
#include "Display/QuiltLayout.hpp"
#include "NodeFixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>

namespace lf::test {
namespace {

using Catch::Matchers::Contains;

// The rig's cameras around a host camera 0.4 m in front of the window, zero-parallax plane on the window.
std::vector<node::Camera> quiltCameras(int count, float aspect) {
    glm::mat4 host(1.0f);
    host[3] = glm::vec4(0.02f, -0.01f, 0.4f, 1.0f);
    const glm::mat4 projection =
        node::perspective(0.7f, aspect, 0.05f, 50.0f, node::DepthConvention::Standard);
    std::vector<node::Camera> cameras;
    for (const display::RigCamera& rig : display::displayRig(host, 0.4f, 30.0, count))
        cameras.push_back(
            {glm::inverse(rig.cameraToWorld), display::shearedProjection(projection, rig.offset, 0.4f)});
    return cameras;
}

} // namespace

TEST_CASE("A quilt of 12 cameras in one execute: each tile is the camera drawn alone", "[node][gpu][quilt]") {
    const int tile = 32;
    const display::QuiltLayout layout = display::layoutForTiles(4, 3, tile, tile);
    node::RunnerOptions quiltOptions = runnerOptions(tile, VK_FORMAT_R8G8B8A8_UNORM);
    quiltOptions.width = std::uint32_t(layout.width);
    quiltOptions.height = std::uint32_t(layout.height);
    node::HostlessRunner quiltRunner(quiltOptions);
    node::HostlessRunner tileRunner(runnerOptions(tile, VK_FORMAT_R8G8B8A8_UNORM));
    auto quiltNode = makeNode(quiltRunner);
    auto tileNode = makeNode(tileRunner);
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(48, 48), nodeGrid(48)));
    node::InstanceDesc desc;
    desc.asset = quiltNode->createAsset(source);
    const node::InstanceId id = quiltNode->createInstance(desc);
    desc.asset = tileNode->createAsset(source);
    tileNode->createInstance(desc);

    const std::vector<node::Camera> cameras = quiltCameras(layout.viewCount(), 1.0f);
    std::vector<node::RunnerView> views;
    for (int i = 0; i < layout.viewCount(); ++i) {
        const display::TileRect rect = display::tileRect(layout, i);
        views.push_back({cameras[std::size_t(i)],
                         {{rect.x, rect.y}, {std::uint32_t(rect.width), std::uint32_t(rect.height)}}});
    }
    const node::RunnerFrame quilt = quiltRunner.render(*quiltNode, views);
    int drawnTiles = 0;
    for (int i = 0; i < layout.viewCount(); ++i) {
        const node::RunnerView alone{cameras[std::size_t(i)], {}};
        const node::RunnerFrame frame = tileRunner.render(*tileNode, std::span(&alone, 1));
        const display::TileRect rect = display::tileRect(layout, i);
        int differing = 0, drawn = 0;
        for (int y = 0; y < tile; ++y)
            for (int x = 0; x < tile; ++x) {
                const std::size_t q =
                    std::size_t(rect.y + y) * std::size_t(layout.width) + std::size_t(rect.x + x);
                const std::size_t t = std::size_t(y) * std::size_t(tile) + std::size_t(x);
                for (int c = 0; c < 4; ++c)
                    differing += quilt.colour.data[q * 4 + std::size_t(c)] !=
                                 frame.colour.data[t * 4 + std::size_t(c)];
                // Depth within float rounding: the sub-step refinement's focus lies between hypotheses, where
                // a tile's rays and the camera's alone round differently (measured: at most 8e-6 of the
                // buffer's depth, in 19 of 12 x 32 x 32 px; with the rectangle's slack gone, 2.1e-5 in one;
                // the colours are identical).
                differing += std::abs(quilt.depth.data[q] - frame.depth.data[t]) > 5e-5f;
                drawn += frame.depth.data[t] < 1.0f;
            }
        INFO("tile " << i);
        CHECK(differing == 0);
        drawnTiles += drawn > tile * tile / 4;
    }
    // Every camera sees the window (a central one 47 % of its tile; the outer ones less, where the points
    // their rays meet past the window's side no view saw, and the light field fades).
    CHECK(drawnTiles == layout.viewCount());
    // One pair of focus maps per camera: twelve times what one camera needs.
    CHECK(quiltNode->instanceMemory(id).focusMaps >= 12 * 2 * std::uint64_t(tile * tile) * 4);
    requireCleanValidation(quiltRunner, *quiltNode);
    requireCleanValidation(tileRunner, *tileNode);
}

TEST_CASE("More cameras than the node draws in one execute are refused", "[node][gpu][quilt]") {
    node::HostlessRunner runner(runnerOptions(16, VK_FORMAT_R8G8B8A8_UNORM));
    auto node = makeNode(runner);
    const std::vector<node::Camera> cameras = quiltCameras(100, 1.0f);
    std::vector<node::RunnerView> views;
    for (int i = 0; i <= int(node::kMaxCameras); ++i)
        views.push_back({cameras[std::size_t(i % 100)], {}});
    CHECK_THROWS_WITH(runner.render(*node, views), Contains("1 to 100 cameras, got 101"));
}

} // namespace lf::test
