// Rays outside the captured aperture (issue 11 item 3): a view contributes only where it saw the point, the
// light field fades where no view did (no stretched edge texels), and a box shows only the content inside it
// (a ray that crosses it empty leaves the host's scene visible instead of ghosts of what lies beyond).
#include "NodeFixtures.hpp"

#include "Node/CameraMath.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

namespace lf::test {
namespace {

constexpr int kSize = 64;

int drawnPixels(const ImageF& depth) {
    int drawn = 0;
    for (float d : depth.data)
        drawn += d < 1.0f ? 1 : 0;
    return drawn;
}

} // namespace

TEST_CASE("Every pixel the node draws shows a point some grid view saw", "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(kSize, VK_FORMAT_R32G32B32A32_SFLOAT));
    auto node = makeNode(runner);
    const GridMetadata grid = nodeGrid(32);
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(32, 32), grid));
    node::InstanceDesc desc;
    desc.asset = node->createAsset(source);
    desc.edges.marginCells = 2.0f; // rays through the margin meet the plane far outside the grid
    node->createInstance(desc);
    // Oblique, close and wide: many rays' points lie outside the nearest views' images.
    const glm::vec3 eye(0.35f, 0.2f, 0.3f);
    const node::Camera camera{glm::lookAt(eye, glm::vec3(-0.2f, -0.1f, -1.0f), glm::vec3(0, 1, 0)),
                              node::perspective(1.3f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
    const node::RunnerView view{camera, {}};
    const node::RunnerFrame frame = runner.render(*node, std::span(&view, 1));

    const glm::dmat4 clipToAsset = glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
    int drawn = 0, unseen = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const float depth = frame.depth.data[std::size_t(y) * kSize + x];
            if (depth >= 1.0f)
                continue;
            ++drawn;
            // The point the node chose for this pixel, from the depth it wrote.
            const glm::dvec4 q = clipToAsset * glm::dvec4((x + 0.5) / kSize * 2.0 - 1.0,
                                                          (y + 0.5) / kSize * 2.0 - 1.0, depth, 1.0);
            const glm::dvec3 p = glm::dvec3(q) / q.w;
            bool seen = false;
            for (int r = 0; r < grid.rows && !seen; ++r) {
                for (int c = 0; c < grid.columns && !seen; ++c) {
                    const glm::dvec2 at = node::projectIntoView(grid, p, c, r);
                    seen = at.x > -0.5 && at.y > -0.5 && at.x < grid.width + 0.5 && at.y < grid.height + 0.5;
                }
            }
            unseen += seen ? 0 : 1;
        }
    }
    INFO("drawn " << drawn << ", of which no view saw the point: " << unseen);
    CHECK(drawn > 300);
    CHECK(unseen == 0);
    requireCleanValidation(runner, *node);
}

TEST_CASE("A box shows the content inside it; a ray that crosses it empty shows the host's scene",
          "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(kSize, VK_FORMAT_R32G32B32A32_SFLOAT));
    auto node = makeNode(runner);
    const GridMetadata grid = nodeGrid(32);
    // A plane at disparity -0.5: 0.1 * fx / 2.5 m behind the window (1.5 m).
    node::LightFieldSource source(makeSyntheticLightField(planeScene(-0.5f), grid));
    const auto asset = node->createAsset(source);
    const double planeDepth = grid.depthFromDisparity(-0.5);
    // From 3 m in front, nearly along the box's axis: most rays that enter its 0.2 m front face reach the
    // plane's depth (1.5 m behind it) before they could leave through a side.
    const node::RunnerView view{
        {glm::lookAt(glm::vec3(0.01f, 0.01f, 3.0f), glm::vec3(0.0f, 0.0f, -2.0f), glm::vec3(0, 1, 0)),
         node::perspective(0.1f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)},
        {}};
    const auto drawnWithDepth = [&](double boxDepth) {
        node::InstanceDesc desc;
        desc.asset = asset;
        desc.proxy = node::ProxyKind::Box;
        desc.boxDepth = float(boxDepth);
        const node::InstanceId id = node->createInstance(desc);
        const int drawn = drawnPixels(runner.render(*node, std::span(&view, 1)).depth);
        node->destroyInstance(id, runner.frame());
        return drawn;
    };
    const int deep = drawnWithDepth(planeDepth * 1.3); // the plane inside the box: drawn
    const int shallow =
        drawnWithDepth(planeDepth * 0.6); // the plane beyond the box: every ray crosses it empty
    INFO("box deeper than the plane: " << deep << " px, shallower: " << shallow << " px");
    CHECK(deep > kSize * kSize / 8);
    CHECK(shallow == 0);
    requireCleanValidation(runner, *node);
}

} // namespace lf::test
