// The colour history (issue 12; docs/node.md "Colour history"): a camera cut (host flag or a jump) gives
// exactly a fresh node's frame, and the history changes the frame otherwise (so that check can fail); a
// static camera shows the frame without the history (the blend of a colour with itself, within RGBA16F
// rounding); stereo eyes keep their own histories (each draws as it does alone), and two instances use
// theirs. With the history off nothing changes: every other node test draws without it.
#include "NodeTemporalFixtures.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace lf::test {
namespace {

constexpr int kSize = kTemporalSize;
using Scene = TemporalScene;

struct Rig : TemporalRig {
    using TemporalRig::TemporalRig;
    void reset(bool history, int count = 1) {
        replaceInstances(count, [&](node::InstanceDesc& desc) { desc.colourHistory = history; });
    }
};

} // namespace

TEST_CASE("A camera cut with the colour history gives the frame of a fresh node", "[node][gpu][temporal]") {
    Scene scene;
    Rig rig(scene.runner, scene.lightField);
    const node::Camera next = cameraAt(0.032f);
    rig.reset(true); // no history yet: what the composite draws alone
    const node::RunnerFrame first = scene.draw(rig, next);
    rig.reset(false);
    CHECK(sameFrame(scene.draw(rig, next), first));
    // Along the path the history is blended in, and the frame differs from a fresh node's.
    rig.reset(true);
    for (float x : kTemporalPath)
        scene.draw(rig, cameraAt(x));
    CHECK_FALSE(sameFrame(scene.draw(rig, next), first));
    // The host's flag, at a pose the history would otherwise follow.
    rig.reset(true);
    for (float x : kTemporalPath)
        scene.draw(rig, cameraAt(x));
    CHECK(sameFrame(scene.draw(rig, next, true), first));
    // A jump beyond the cut distance (a quarter of the camera's distance to the grid).
    const node::Camera far = cameraAt(-0.15f, 0.1f);
    const node::RunnerFrame jumped = scene.draw(rig, far);
    rig.reset(false);
    CHECK(sameFrame(jumped, scene.draw(rig, far)));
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
    for (float x : kTemporalPath) {
        const node::RunnerView eyes[] = {{cameraAt(x - 0.03f), {{0, 0}, {kSize / 2, kSize}}},
                                         {cameraAt(x + 0.03f), {{kSize / 2, 0}, {kSize / 2, kSize}}}};
        both.push_back(scene.runner.render(*pair.node, eyes));
    }
    for (int eye = 0; eye < 2; ++eye) {
        alone.reset(true);
        for (std::size_t f = 0; f < kTemporalPath.size(); ++f) {
            const float x = kTemporalPath[f] + (eye == 0 ? -0.03f : 0.03f);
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
    for (float x : kTemporalPath)
        two.push_back(scene.draw(pair, cameraAt(x)));
    CHECK_FALSE(sameFrame(two.back(), [&] {
        alone.reset(false, 2);
        return scene.draw(alone, cameraAt(kTemporalPath.back()));
    }())); // the histories are used
    requireCleanValidation(scene.runner, *pair.node);
    requireCleanValidation(scene.runner, *alone.node);
}

} // namespace lf::test
