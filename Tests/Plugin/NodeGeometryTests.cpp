// Must-show 2: on a synthetic grid of a textured plane at a known depth, the depth the node writes is within
// 1 % of the truth, for cameras on and off the camera plane, with standard and reverse-Z depth, in every
// focus mode. The live scan is checked with brute force (every hypothesis: a depth error is then the ray
// maths') and with the default pyramid, whose coarse pass may settle a 2 x 2 block more than its refine steps
// away on the blurred level: there at least 99 % of the pixels must be within 1 %.
#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace lf::test {
namespace {

constexpr float kPlaneDisparity = 0.8f; // a hypothesis of nodeGrid()'s range

// Whether every view of the grid sees the point at least `margin` px inside its image: elsewhere the views
// hold no information about the point's depth (samples are clamped to the image edge).
bool seenByEveryView(const GridMetadata& grid, const glm::vec3& point, double margin) {
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.columns; ++c) {
            const glm::dvec2 p = node::projectIntoView(grid, point, c, r);
            if (p.x < margin || p.y < margin || p.x > grid.width - margin || p.y > grid.height - margin)
                return false;
        }
    }
    return true;
}

struct DepthCheck {
    int outside = 0;    // covered pixels whose point some view does not see
    int covered = 0;    // pixels the light field covers and every view sees
    int within = 0;     // of those, within 1 % of the true view depth
    double worst = 0.0; // largest relative error
};

// Compares the written depth with the true view-space depth of the plane along each covered pixel's ray.
DepthCheck checkDepth(const GridMetadata& grid, const node::RunnerFrame& frame, const node::Camera& camera,
                      float planeZ, double clearDepth) {
    const glm::mat4 inverse = glm::inverse(camera.projection * camera.view);
    const glm::vec3 eye = glm::vec3(glm::inverse(camera.view)[3]);
    DepthCheck check;
    for (int y = 0; y < frame.depth.height; ++y) {
        for (int x = 0; x < frame.depth.width; ++x) {
            const float written = frame.depth.data[std::size_t(y) * frame.depth.width + x];
            if (written == clearDepth)
                continue;
            const glm::vec2 ndc =
                (glm::vec2(x, y) + 0.5f) / glm::vec2(frame.depth.width, frame.depth.height) * 2.0f - 1.0f;
            const glm::vec4 q = inverse * glm::vec4(ndc, 0.5f, 1.0f);
            const glm::vec3 direction = glm::vec3(q) / q.w - eye;
            const glm::vec3 hit = eye + direction * ((planeZ - eye.z) / direction.z);
            if (!seenByEveryView(grid, hit, 4.0)) { // block radius 3 px + the bilinear footprint
                ++check.outside;
                continue;
            }
            const double truth = -(camera.view * glm::vec4(hit, 1.0f)).z;
            const double measured = node::viewDepthFromBuffer(camera.projection, written);
            const double error = std::abs(measured - truth) / truth;
            ++check.covered;
            check.within += error <= 0.01 ? 1 : 0;
            check.worst = std::max(check.worst, error);
        }
    }
    return check;
}

} // namespace

TEST_CASE("Written depth matches a plane at a known depth", "[node][gpu]") {
    const GridMetadata grid = nodeGrid(64);
    const LightField lightField = makeSyntheticLightField(planeScene(kPlaneDisparity, 3), grid);
    const float planeZ = -float(grid.depthFromDisparity(kPlaneDisparity)); // ≈ −2 m
    const auto convention = GENERATE(node::DepthConvention::Standard, node::DepthConvention::Reverse);
    node::HostlessRunner runner(runnerOptions(64, VK_FORMAT_R8G8B8A8_UNORM, convention));
    const auto [focus, scan] = GENERATE(std::pair{node::FocusMode::Live, ScanMethod::BruteForce},
                                        std::pair{node::FocusMode::Live, ScanMethod::Pyramid},
                                        std::pair{node::FocusMode::Precomputed, ScanMethod::Pyramid},
                                        std::pair{node::FocusMode::Hybrid, ScanMethod::Pyramid});
    node::NodeSettings settings;
    settings.focus.scan = scan;
    // Brute force checks the ray maths on a plane that lies exactly on a hypothesis: without the sub-step
    // refinement, which moves the choice between hypotheses by the cost curve's shape (the pyramid keeps it).
    settings.focus.subStep = scan != ScanMethod::BruteForce;
    auto node = makeNode(runner, settings);
    node::LightFieldSource source(lightField);
    // Every texel exact, but the pyramid's live scan: 99 % (see the top of this file).
    const auto required = [&](int covered) {
        return focus == node::FocusMode::Live && scan == ScanMethod::Pyramid ? int(std::ceil(0.99 * covered))
                                                                             : covered;
    };
    node::AssetOptions assetOptions;
    assetOptions.computeCellMaps = true; // per-cell maps computed in memory, as the cooker stores them
    node::InstanceDesc instance;
    instance.asset = node->createAsset(source, assetOptions);
    instance.focus = focus;
    node->createInstance(instance);
    INFO("focus mode " << int(focus) << ", scan " << int(scan) << ", depth convention " << int(convention));
    const double clearDepth = convention == node::DepthConvention::Standard ? 1.0 : 0.0;
    const float far = convention == node::DepthConvention::Standard ? 50.0f : INFINITY;

    SECTION("camera on the plane, capture orientation") {
        const node::Camera camera = node::captureCamera(grid, 0.6f, 1.3f, 0.05f, 50.0f, convention);
        const node::RunnerView view{camera, {}};
        const DepthCheck check =
            checkDepth(grid, runner.render(*node, std::span(&view, 1)), camera, planeZ, clearDepth);
        INFO("covered and seen " << check.covered << " (not seen by every view: " << check.outside << ")"
                                 << ", within 1 %: " << check.within << ", worst " << check.worst);
        CHECK(check.covered + check.outside == 64 * 64);
        CHECK(check.covered > 64 * 64 / 2);
        CHECK(check.within >= required(check.covered));
    }
    SECTION("camera off the plane, rotated, another field of view") {
        node::Camera camera;
        camera.view = glm::lookAt(glm::vec3(0.03f, -0.02f, 0.25f), glm::vec3(-0.1f, 0.05f, -2.0f),
                                  glm::normalize(glm::vec3(0.1f, 1.0f, 0.0f)));
        camera.projection = node::perspective(0.9f, 1.0f, 0.05f, far, convention);
        const node::RunnerView view{camera, {}};
        const DepthCheck check =
            checkDepth(grid, runner.render(*node, std::span(&view, 1)), camera, planeZ, clearDepth);
        INFO("covered and seen " << check.covered << " (not seen by every view: " << check.outside << ")"
                                 << ", within 1 %: " << check.within << ", worst " << check.worst);
        CHECK(check.covered > 64 * 64 / 4);
        CHECK(check.within >= required(check.covered));
    }
    requireCleanValidation(runner, *node);
}

} // namespace lf::test
