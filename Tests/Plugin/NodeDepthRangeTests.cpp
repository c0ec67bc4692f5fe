// Must-show 1 of issue 11: light field content far beyond the host camera's far plane never disappears.
// A window whose content lies 10x beyond the far plane (standard depth, reverse-Z with a finite far plane,
// reverse-Z with an infinite one) covers exactly the pixels whose rays meet the window quad, in every depth
// mode, and host geometry occludes it as each mode says: in front of the window always; between the window
// and its content in `exact` (the content's clamped depth) and `none` (a backdrop), not in `proxy` (the
// window's own depth).
#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

namespace lf::test {
namespace {

constexpr int kSize = 64;
constexpr float kNear = 0.05f;
constexpr float kFar = 1.8f; // the content lies 19 m behind the window, 0.5 m in front of the camera
const glm::vec4 kClear{0.1234f, 0.5678f, 0.9012f, 1.0f};
const glm::vec4 kFront{1.0f, 0.0f, 1.0f, 1.0f};   // an occluder 0.3 m from the camera
const glm::vec4 kBetween{0.0f, 1.0f, 0.0f, 1.0f}; // one 1.0 m from the camera: behind the window

// The node grid with d0 = 1.2: its range [-1.1, 2.0] spans 1.2 m .. 38 m behind the window.
GridMetadata farGrid() {
    GridMetadata grid = nodeGrid(32);
    grid.d0 = 1.2;
    return grid;
}

struct Setup {
    const char* name;
    node::DepthConvention depth;
    float far;
};

glm::vec4 pixel(const ImageF& image, int x, int y) {
    const float* p = &image.data[(std::size_t(y) * image.width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
}

// The depth-buffer value of a point `distance` m in front of the camera.
float bufferDepth(const glm::mat4& projection, float distance) {
    const glm::vec4 clip = projection * glm::vec4(0.0f, 0.0f, -distance, 1.0f);
    return clip.z / clip.w;
}

enum class Coverage { Outside, Inside, Edge, Partial };

// Whether the ray through target position (x, y) (pixel centres at .5) meets the window quad (|x|, |y| <=
// half extent at asset z = 0), in double precision; rays within 1e-5 m of its border (float rounding on the
// GPU is ~1e-7 m here) are left to either side. `hit`: where the ray meets the quad's plane.
Coverage rayCoverage(const glm::dmat4& clipToAsset, const glm::dvec3& camera, double x, double y, double half,
                     glm::dvec3& hit) {
    const glm::dvec2 ndc(x / kSize * 2.0 - 1.0, y / kSize * 2.0 - 1.0);
    const glm::dvec4 q = clipToAsset * glm::dvec4(ndc, 0.5, 1.0);
    const glm::dvec3 direction = glm::dvec3(q) / q.w - camera;
    if (direction.z >= 0.0)
        return Coverage::Outside;
    hit = camera + (-camera.z / direction.z) * direction;
    const double outside = std::max(std::abs(hit.x), std::abs(hit.y)) - half;
    if (std::abs(outside) < 1e-5)
        return Coverage::Edge;
    return outside < 0.0 ? Coverage::Inside : Coverage::Outside;
}

// The same for pixel (x, y) as the node draws it with `samples` rays a pixel
// (NodeSettings::footprintSamples): its centre, and with 4 the 2 x 2 box at +-1/4 px. Partial: some of those
// rays meet the quad, not all (the pixel's footprint straddles its border, and the node draws it with partial
// coverage). `hits`: where each ray meets the quad's plane (the centre first).
Coverage analyticCoverage(const glm::dmat4& clipToAsset, const glm::dvec3& camera, int x, int y, double half,
                          int samples, std::vector<glm::dvec3>& hits) {
    hits.assign(samples == 4 ? 5 : 1, glm::dvec3(0.0));
    int inside = 0, outside = 0;
    for (std::size_t i = 0; i < hits.size(); ++i) {
        const double dx = i == 0 ? 0.0 : ((i - 1) & 1 ? 0.25 : -0.25);
        const double dy = i == 0 ? 0.0 : ((i - 1) & 2 ? 0.25 : -0.25);
        const Coverage c = rayCoverage(clipToAsset, camera, x + 0.5 + dx, y + 0.5 + dy, half, hits[i]);
        if (c == Coverage::Edge)
            return Coverage::Edge;
        inside += c == Coverage::Inside ? 1 : 0;
        outside += c == Coverage::Outside ? 1 : 0;
    }
    return outside == 0 ? Coverage::Inside : inside == 0 ? Coverage::Outside : Coverage::Partial;
}

} // namespace

TEST_CASE("Content 10x beyond the far plane covers exactly the window's pixels in every depth mode",
          "[node][gpu]") {
    const Setup setup = GENERATE(Setup{"standard", node::DepthConvention::Standard, kFar},
                                 Setup{"reverse-Z", node::DepthConvention::Reverse, kFar},
                                 Setup{"reverse-Z, infinite far", node::DepthConvention::Reverse,
                                       std::numeric_limits<float>::infinity()});
    const node::DepthMode mode =
        GENERATE(node::DepthMode::Exact, node::DepthMode::Proxy, node::DepthMode::None);
    const int samples = GENERATE(1, 4); // footprint rays a pixel (4: the default)
    INFO(setup.name << ", depth mode " << int(mode) << ", " << samples << " rays a pixel");

    node::RunnerOptions options = runnerOptions(kSize, VK_FORMAT_R32G32B32A32_SFLOAT, setup.depth);
    options.clearColour = kClear;
    node::HostlessRunner runner(options);
    auto node = makeNode(runner);
    node::NodeSettings settings = node->settings();
    settings.footprintSamples = samples;
    node->setSettings(settings);
    const GridMetadata grid = farGrid();
    node::LightFieldSource source(makeSyntheticLightField(planeScene(-1.0f), grid)); // 19 m behind
    node::InstanceDesc desc;
    desc.asset = node->createAsset(source);
    desc.depth = mode;
    node->createInstance(desc);

    const glm::vec3 eye(0.023f, 0.011f, 0.5f);
    const node::Camera camera{glm::lookAt(eye, glm::vec3(-0.01f, 0.0f, -1.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
                              node::perspective(0.9f, 1.0f, kNear, setup.far, setup.depth)};
    REQUIRE(grid.depthFromDisparity(-1.0) > 10.0 * kFar);
    // Two occluders over the window's left half: one in front of it, one between it and the content.
    const node::Occluder front{8, 20, 16, 10, bufferDepth(camera.projection, 0.3f), kFront};
    const node::Occluder between{8, 34, 16, 10, bufferDepth(camera.projection, 1.0f), kBetween};
    const node::Occluder occluders[] = {front, between};
    const node::RunnerView view{camera, {}};
    const node::RunnerFrame frame = runner.render(*node, std::span(&view, 1), occluders);

    const glm::dmat4 clipToAsset = glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
    const double half = 0.5 * (grid.columns - 1) * grid.spacingX;
    const float clearDepth = setup.depth == node::DepthConvention::Standard ? 1.0f : 0.0f;
    const auto inside = [](const node::Occluder& o, int x, int y) {
        return x >= o.x && x < o.x + o.width && y >= o.y && y < o.y + o.height;
    };
    int covered = 0, shown = 0, holes = 0, spill = 0, edge = 0, partial = 0;
    std::vector<glm::dvec3> hits;
    int frontShown = 0, betweenShown = 0, betweenCovered = 0, badDepth = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const Coverage c = analyticCoverage(clipToAsset, glm::dvec3(eye), x, y, half, samples, hits);
            const glm::vec4 colour = pixel(frame.colour, x, y);
            const float depth = frame.depth.data[std::size_t(y) * kSize + x];
            if (inside(front, x, y)) {
                frontShown += colour == kFront ? 1 : 0; // host geometry in front of the window wins
                continue;
            }
            if (c == Coverage::Edge) {
                ++edge;
                continue;
            }
            const bool lightField = colour != kClear && colour != kBetween;
            if (inside(between, x, y)) {
                if (c != Coverage::Outside) {
                    ++betweenCovered;
                    betweenShown += colour == kBetween ? 1 : 0;
                }
                continue;
            }
            if (c == Coverage::Outside) {
                spill += lightField ? 1 : 0;
                continue;
            }
            ++covered;
            partial += c == Coverage::Partial ? 1 : 0;
            holes += lightField ? 0 : 1;
            shown += lightField ? 1 : 0;
            if (!lightField)
                continue;
            // The depth each mode writes.
            if (mode == node::DepthMode::None) {
                badDepth += depth == clearDepth ? 0 : 1;
            } else if (mode == node::DepthMode::Proxy) {
                // The window's depth where the centre ray meets it, or (a partial pixel whose centre misses
                // it) where one of the footprint's rays does.
                bool onWindow = false;
                for (const glm::dvec3& hit : hits) {
                    const glm::dvec4 clip =
                        glm::dmat4(camera.projection) * glm::dmat4(camera.view) * glm::dvec4(hit, 1.0);
                    onWindow = onWindow || std::abs(depth - float(clip.z / clip.w)) < 1e-5f;
                }
                badDepth += onWindow ? 0 : 1;
            } else if (std::isinf(setup.far)) {
                // Reverse-Z to infinity: the content's own depth, 18..21 m away.
                badDepth += depth > kNear / 21.0f && depth < kNear / 18.0f ? 0 : 1;
            } else {
                // Beyond the far plane: clamped just inside it (the depth test against the cleared far
                // value still passes).
                badDepth += depth != clearDepth && std::abs(depth - clearDepth) < 1e-6f ? 0 : 1;
            }
        }
    }
    CHECK(covered > 300);       // the window covers a good part of the frame
    CHECK(edge < covered / 50); // few pixels are too close to its border to say
    CHECK(holes == 0);          // every covered pixel shows the light field, partly covered ones too
    CHECK((samples == 4 ? partial > 20 : partial == 0)); // 4 rays: the window's border pixels are partial
    CHECK(spill == 0);                                   // and no other pixel does
    CHECK(shown > 200);
    CHECK(frontShown == front.width * front.height);
    CHECK(betweenCovered > 50);
    if (mode == node::DepthMode::Proxy)
        CHECK(betweenShown == 0); // the window's depth is in front of the occluder
    else
        CHECK(betweenShown == betweenCovered); // the content (clamped) or the backdrop is behind it
    CHECK(badDepth == 0);
    requireCleanValidation(runner, *node);
}

} // namespace lf::test
