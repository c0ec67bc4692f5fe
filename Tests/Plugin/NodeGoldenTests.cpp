// Must-show 3: golden images (lavapipe, small, with tolerance) of off-plane and rotated cameras through a
// window and around a box, and of opaque host objects in front of and behind the light field content.
// The goldens in Tests/Data/golden were produced by this test with LF_UPDATE_GOLDEN=1 and reviewed.
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

namespace lf::test {
namespace {

constexpr int kSize = 96;
constexpr double kGoldenPsnr = 40.0;

void compareWithGolden(const ImageF& colour, const std::string& name) {
    const std::filesystem::path golden = std::filesystem::path(LF_GOLDEN_DIR) / (name + ".png");
    const ImageRGBA8 rendered = toRGBA8(colour);
    writePng(std::filesystem::path(LF_TEST_TMP) / ("node_" + name + ".png"), rendered);
    if (const char* update = std::getenv("LF_UPDATE_GOLDEN"); update && std::string(update) == "1") {
        writePng(golden, rendered);
        WARN("updated golden " << golden.string());
        return;
    }
    REQUIRE(std::filesystem::exists(golden));
    const double p = psnr(toFloat(loadImage(golden)), toFloat(rendered));
    INFO(name << ": PSNR " << p << " dB against " << golden.string());
    CHECK(p >= kGoldenPsnr);
}

struct Scene {
    std::unique_ptr<node::HostlessRunner> runner;
    std::unique_ptr<node::LightFieldNode> node;
    GridMetadata grid;
};

Scene makeScene(node::ProxyKind proxy) {
    Scene scene;
    scene.grid = nodeGrid(64);
    scene.runner = std::make_unique<node::HostlessRunner>(runnerOptions(kSize, VK_FORMAT_R8G8B8A8_UNORM));
    scene.node = makeNode(*scene.runner);
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(64, 64), scene.grid));
    node::InstanceDesc instance;
    instance.asset = scene.node->createAsset(source);
    instance.proxy = proxy;
    if (proxy == node::ProxyKind::Box) {
        instance.edges.marginCells =
            1.0f; // a box one cell wider than the grid; its sides use the nearest views
        instance.edges.fadeCells = 0.0f;
    }
    scene.node->createInstance(instance);
    return scene;
}

node::Camera lookAt(glm::vec3 eye, glm::vec3 target, float fovY) {
    return {glm::lookAt(eye, target, glm::vec3(0.0f, 1.0f, 0.0f)),
            node::perspective(fovY, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
}

int pixelsOf(const ImageF& image, int x0, int y0, int x1, int y1, glm::vec3 colour) {
    int count = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const float* p = &image.data[(std::size_t(y) * image.width + x) * 4];
            count += glm::length(glm::vec3(p[0], p[1], p[2]) - colour) < 0.01f ? 1 : 0;
        }
    return count;
}

} // namespace

TEST_CASE("Golden: an off-plane rotated camera through a window", "[node][gpu][golden]") {
    Scene scene = makeScene(node::ProxyKind::Window);
    const node::RunnerView view{lookAt({0.05f, 0.04f, 0.3f}, {-0.2f, -0.1f, -3.0f}, 0.9f), {}};
    const node::RunnerFrame frame = scene.runner->render(*scene.node, std::span(&view, 1));
    compareWithGolden(frame.colour, "window_offplane");
    requireCleanValidation(*scene.runner, *scene.node);
}

TEST_CASE("Golden: a camera beside a box proxy", "[node][gpu][golden]") {
    Scene scene = makeScene(node::ProxyKind::Box);
    const node::RunnerView view{lookAt({0.45f, 0.2f, 0.4f}, {0.0f, 0.0f, -1.2f}, 0.9f), {}};
    const node::RunnerFrame frame = scene.runner->render(*scene.node, std::span(&view, 1));
    compareWithGolden(frame.colour, "box_side");
    requireCleanValidation(*scene.runner, *scene.node);
}

TEST_CASE("Golden: opaque host objects in front of and behind the light field", "[node][gpu][golden]") {
    Scene scene = makeScene(node::ProxyKind::Window);
    const node::Camera camera =
        node::captureCamera(scene.grid, 1.0f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard);
    // Depth-buffer values of view depths: 0.5 m is in front of all content (>= 1.68 m), 20 m behind it all.
    const auto bufferDepth = [&](float z) {
        const glm::vec4 clip = camera.projection * glm::vec4(0.0f, 0.0f, -z, 1.0f);
        return clip.z / clip.w;
    };
    const glm::vec3 front(1.0f, 0.0f, 1.0f);
    const glm::vec3 behind(0.0f, 1.0f, 0.0f);
    const node::Occluder occluders[] = {
        {8, 30, 30, 36, bufferDepth(0.5f), glm::vec4(front, 1.0f)},
        {58, 30, 30, 36, bufferDepth(20.0f), glm::vec4(behind, 1.0f)},
    };
    const node::RunnerView view{camera, {}};
    const node::RunnerFrame frame = scene.runner->render(*scene.node, std::span(&view, 1), occluders);
    // The near object hides the light field; the light field hides the far one.
    CHECK(pixelsOf(frame.colour, 8, 30, 38, 66, front) == 30 * 36);
    CHECK(pixelsOf(frame.colour, 58, 30, 88, 66, behind) == 0);
    compareWithGolden(frame.colour, "occluders");
    requireCleanValidation(*scene.runner, *scene.node);
}

} // namespace lf::test
