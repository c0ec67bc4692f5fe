// The colour history (issue 12; docs/node.md "Colour history"): a camera cut (host flag or a jump) gives
// exactly a fresh node's frame, and the history changes the frame otherwise (so that check can fail); a
// static camera shows the frame without the history (the blend of a colour with itself, within RGBA16F
// rounding); stereo eyes keep their own histories (each draws as it does alone), and two instances use
// theirs. With the history off nothing changes: every other node test draws without it.
#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace lf::test {
namespace {

constexpr int kSize = 32;

// A camera 0.3 m in front of the window, `x` m to the right, looking at the grid's centre.
node::Camera cameraAt(float x, float y = 0.0f) {
    return {glm::lookAt(glm::vec3(x, y, 0.3f), glm::vec3(0.0f, 0.0f, -2.0f), glm::vec3(0, 1, 0)),
            node::perspective(0.9f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
}

struct Rig {
    std::unique_ptr<node::LightFieldNode> node;
    std::shared_ptr<node::NodeAsset> asset;
    std::vector<node::InstanceId> instances;

    Rig(node::HostlessRunner& runner, const LightField& lightField) : node(makeNode(runner)) {
        asset = node->createAsset(std::make_shared<node::LightFieldSource>(lightField));
    }
    // Replaces the instances with `count` new ones (side by side): the next frame starts with no history.
    void reset(bool history, int count = 1) {
        for (node::InstanceId id : instances)
            node->destroyInstance(id, 0);
        instances.clear();
        for (int i = 0; i < count; ++i) {
            node::InstanceDesc desc;
            desc.asset = asset;
            desc.colourHistory = history;
            desc.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.12f * float(i), 0.0f, 0.0f));
            instances.push_back(node->createInstance(desc));
        }
    }
};

struct Scene {
    Scene()
        : lightField(makeSyntheticLightField(layeredScene(kSize, kSize), nodeGrid(kSize))),
          runner(runnerOptions(kSize)) {}
    LightField lightField;
    node::HostlessRunner runner;

    node::RunnerFrame draw(Rig& rig, const node::Camera& camera, bool cut = false) {
        const node::RunnerView view{camera, {}};
        return runner.render(*rig.node, std::span(&view, 1), {}, cut);
    }
};

bool same(const node::RunnerFrame& a, const node::RunnerFrame& b) {
    return a.colour.data == b.colour.data && a.depth.data == b.depth.data;
}

// 8 mm steps: about a hypothesis step of parallax for the nearest layer per frame (at 32 px).
const std::vector<float> kPath{0.008f, 0.016f, 0.024f};

} // namespace

TEST_CASE("A camera cut with the colour history gives the frame of a fresh node", "[node][gpu][temporal]") {
    Scene scene;
    Rig rig(scene.runner, scene.lightField);
    const node::Camera next = cameraAt(0.032f);
    rig.reset(true); // no history yet: what the composite draws alone
    const node::RunnerFrame first = scene.draw(rig, next);
    rig.reset(false);
    CHECK(same(scene.draw(rig, next), first));
    // Along the path the history is blended in, and the frame differs from a fresh node's.
    rig.reset(true);
    for (float x : kPath)
        scene.draw(rig, cameraAt(x));
    CHECK_FALSE(same(scene.draw(rig, next), first));
    // The host's flag, at a pose the history would otherwise follow.
    rig.reset(true);
    for (float x : kPath)
        scene.draw(rig, cameraAt(x));
    CHECK(same(scene.draw(rig, next, true), first));
    // A jump beyond the cut distance (a quarter of the camera's distance to the grid).
    const node::Camera far = cameraAt(-0.15f, 0.1f);
    const node::RunnerFrame jumped = scene.draw(rig, far);
    rig.reset(false);
    CHECK(same(jumped, scene.draw(rig, far)));
    requireCleanValidation(scene.runner, *rig.node);
}

TEST_CASE("A static camera with the colour history shows the frame without it", "[node][gpu][temporal]") {
    Scene scene;
    Rig rig(scene.runner, scene.lightField);
    const node::Camera camera = cameraAt(0.016f);
    rig.reset(false);
    const node::RunnerFrame plain = scene.draw(rig, camera);
    rig.reset(true);
    node::RunnerFrame steady;
    for (int frame = 0; frame < 4; ++frame)
        steady = scene.draw(rig, camera);
    // The history is the same colour at the same pixel: blending it changes at most its RGBA16F rounding.
    int largest = 0;
    for (std::size_t i = 0; i < plain.colour.data.size(); ++i)
        largest = std::max(largest, std::abs(int(plain.colour.data[i]) - int(steady.colour.data[i])));
    INFO("largest difference " << largest << " of 255");
    CHECK(largest <= 1);
    CHECK(plain.depth.data == steady.depth.data);
    requireCleanValidation(scene.runner, *rig.node);
}

TEST_CASE("With the colour history, stereo eyes draw as each eye alone, and two instances use theirs",
          "[node][gpu][temporal]") {
    Scene scene;
    Rig pair(scene.runner, scene.lightField);
    Rig alone(scene.runner, scene.lightField);
    pair.reset(true);
    std::vector<node::RunnerFrame> both;
    for (float x : kPath) {
        const node::RunnerView eyes[] = {{cameraAt(x - 0.03f), {{0, 0}, {kSize / 2, kSize}}},
                                         {cameraAt(x + 0.03f), {{kSize / 2, 0}, {kSize / 2, kSize}}}};
        both.push_back(scene.runner.render(*pair.node, eyes));
    }
    for (int eye = 0; eye < 2; ++eye) {
        alone.reset(true);
        for (std::size_t f = 0; f < kPath.size(); ++f) {
            const float x = kPath[f] + (eye == 0 ? -0.03f : 0.03f);
            const node::RunnerView view{cameraAt(x), {{eye * kSize / 2, 0}, {kSize / 2, kSize}}};
            const node::RunnerFrame single = scene.runner.render(*alone.node, std::span(&view, 1));
            for (int y = 0; y < kSize; ++y)
                for (int px = eye * kSize / 2; px < (eye + 1) * kSize / 2; ++px)
                    for (int c = 0; c < 4; ++c)
                        REQUIRE(both[f].colour.at(px, y, c) == single.colour.at(px, y, c));
        }
    }
    // Two instances side by side, each with its history, as each drawn in a node of its own.
    pair.reset(true, 2);
    std::vector<node::RunnerFrame> two;
    for (float x : kPath)
        two.push_back(scene.draw(pair, cameraAt(x)));
    CHECK_FALSE(same(two.back(), [&] {
        alone.reset(false, 2);
        return scene.draw(alone, cameraAt(kPath.back()));
    }())); // the histories are used
    requireCleanValidation(scene.runner, *pair.node);
    requireCleanValidation(scene.runner, *alone.node);
}

} // namespace lf::test
