// The temporal prior of the live and hybrid focus (issue 12 item 2, must-show 4): a camera cut (host flag or
// a jump) gives exactly a fresh node's frame; a static camera converges to the full scan's focus on every
// pixel the full scan resolves (the still camera's refresh); a moving camera's scan turns draw as scanning
// every frame on all but a few pixels; stereo, several instances and a streamed asset
// draw with the prior as each camera, instance and resident asset does alone; and with the prior off, every
// frame of a moving camera is exactly a fresh node's (nothing is carried between frames).
//
// A new instance has no history, so "a fresh node" is a new instance in a node of its own (pipelines are
// compiled once per node: the tests keep their nodes few).
#include "NodeTemporalFixtures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace lf::test {
namespace {

constexpr int kSize = kTemporalSize;
using Scene = TemporalScene;

struct Rig : TemporalRig {
    Rig(node::HostlessRunner& runner, const LightField& lightField, bool hybrid, int residentViews = 0,
        const node::NodeSettings& settings = {})
        : TemporalRig(runner, lightField, assetOptions(hybrid, residentViews), settings) {}
    void reset(bool prior, node::FocusMode mode, int count = 1) {
        replaceInstances(count, [&](node::InstanceDesc& desc) {
            desc.focus = mode;
            desc.temporalPrior = prior;
        });
    }
    static node::AssetOptions assetOptions(bool hybrid, int residentViews) {
        node::AssetOptions options;
        options.residentViews = residentViews;
        options.computeCellMaps = hybrid;
        return options;
    }
};

// Two live instances with the prior on, in nodes of their own on one scene: with the default settings and
// with `changed`.
struct DefaultAndChanged {
    explicit DefaultAndChanged(const node::NodeSettings& changed)
        : defaults(scene.runner, scene.lightField, false),
          other(scene.runner, scene.lightField, false, 0, changed) {
        defaults.reset(true, node::FocusMode::Live);
        other.reset(true, node::FocusMode::Live);
    }
    Scene scene;
    Rig defaults;
    Rig other;
};

// The camera's distance along its axis to what a pixel's depth-buffer value shows (0 where nothing is).
float viewDepth(const node::Camera& camera, const ImageF& depth, int x, int y) {
    const float value = depth.at(x, y);
    if (value >= 1.0f)
        return 0.0f;
    const glm::vec4 ndc{(float(x) + 0.5f) / float(depth.width) * 2.0f - 1.0f,
                        (float(y) + 0.5f) / float(depth.height) * 2.0f - 1.0f, value, 1.0f};
    const glm::vec4 view = glm::inverse(camera.projection) * ndc;
    return -view.z / view.w;
}

} // namespace

TEST_CASE("A camera cut with the temporal prior gives the frame of a fresh node", "[node][gpu][temporal]") {
    Scene scene;
    for (const node::FocusMode mode : {node::FocusMode::Live, node::FocusMode::Hybrid}) {
        INFO((mode == node::FocusMode::Live ? "live" : "hybrid"));
        Rig rig(scene.runner, scene.lightField, mode == node::FocusMode::Hybrid);
        const node::Camera next = cameraAt(0.032f);
        // A new instance (no history) at the next pose: a fresh node's frame.
        rig.reset(true, mode);
        const node::RunnerFrame first = scene.draw(rig, next);
        // Without a cut the prior is used at the next pose, and the frame differs from a fresh node's (so
        // the checks below can fail).
        rig.reset(true, mode);
        for (float x : kTemporalPath)
            scene.draw(rig, cameraAt(x));
        CHECK_FALSE(sameFrame(scene.draw(rig, next), first));
        // A jump beyond the cut distance (a quarter of the camera's distance to the grid) is a cut.
        const node::Camera far = cameraAt(-0.15f, 0.1f);
        const node::RunnerFrame jumped = scene.draw(rig, far);
        // The host's flag, at a pose the prior would otherwise follow.
        rig.reset(true, mode);
        for (float x : kTemporalPath)
            scene.draw(rig, cameraAt(x));
        CHECK(sameFrame(scene.draw(rig, next, true), first));
        rig.reset(true, mode);
        CHECK(sameFrame(jumped, scene.draw(rig, far)));
        requireCleanValidation(scene.runner, *rig.node);
    }
}

TEST_CASE("A static camera with the temporal prior converges to the full scan's focus",
          "[node][gpu][temporal]") {
    // 64 px: at 32 the views' texture leaves too few pixels that the pyramid and brute force agree on.
    constexpr int size = 64;
    Scene scene(size);
    const node::Camera camera = cameraAt(0.01f);
    Rig full(scene.runner, scene.lightField, false);
    full.reset(false, node::FocusMode::Live);
    const node::RunnerFrame reference = scene.draw(full, camera);
    // The pixels the full scan resolves: where the default pyramid finds what a brute-force scan of every
    // hypothesis finds (the prior's fallback and refresh scan by brute force).
    node::NodeSettings bruteSettings;
    bruteSettings.focus.scan = ScanMethod::BruteForce;
    Rig brute(scene.runner, scene.lightField, false, 0, bruteSettings);
    brute.reset(false, node::FocusMode::Live);
    const node::RunnerFrame exhaustive = scene.draw(brute, camera);
    // With the prior: start from another pose, so the first frame at the camera scans around a reprojected
    // prior; then the camera stays. Each still frame gives one in refreshPeriod of the map's tiles the full
    // scan and scans the others around the previous frame's unfiltered map, so after refreshPeriod still
    // frames every texel holds its full scan's minimum (the narrow scan around it finds it again). Without
    // the refresh (refreshPeriod 0) a texel whose narrow window around the filtered prior holds a local
    // minimum keeps it: measured below, as the count the refresh closes. followSteps 0 gives every texel
    // whose minimum leaves the window the full scan at once; the default follows the descent 3 hypotheses
    // first.
    const int period = node::TemporalSettings{}.refreshPeriod;
    REQUIRE(period > 0);
    struct Case {
        int follow;
        int refresh;
    };
    for (const Case test : {Case{0, period}, Case{node::TemporalSettings{}.followSteps, period},
                            Case{node::TemporalSettings{}.followSteps, 0}}) {
        node::NodeSettings settings;
        settings.temporal.followSteps = test.follow;
        settings.temporal.refreshPeriod = test.refresh;
        Rig prior(scene.runner, scene.lightField, false, 0, settings);
        prior.reset(true, node::FocusMode::Live);
        scene.draw(prior, cameraAt(0.0f));
        node::RunnerFrame converged;
        // One moving frame, then refreshPeriod still frames after the first (whose prior is the moving
        // frame's unfiltered map), and one more: the map stays the full scan's once it is.
        for (int frame = 0; frame < period + 3; ++frame)
            converged = scene.draw(prior, camera);
        int resolved = 0;
        int agree = 0;
        int covered = 0;
        int sameAsBrute = 0;
        float worst = 0.0f;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float z = viewDepth(camera, reference.depth, x, y);
                const float zBrute = viewDepth(camera, exhaustive.depth, x, y);
                const float zConverged = viewDepth(camera, converged.depth, x, y);
                if (zBrute > 0.0f) {
                    ++covered;
                    sameAsBrute += std::abs(zConverged - zBrute) <= 1e-4f * zBrute ? 1 : 0;
                }
                if (z <= 0.0f || std::abs(z - zBrute) > 1e-4f * z)
                    continue;
                ++resolved;
                const float error = std::abs(zConverged - z) / z;
                worst = std::max(worst, error);
                agree += error <= 1e-4f ? 1 : 0;
            }
        INFO("followSteps " << test.follow << ", refreshPeriod " << test.refresh << ": " << resolved
                            << " resolved pixels, " << agree
                            << " within 1e-4 in depth, worst relative depth error " << worst << "; "
                            << sameAsBrute << " of " << covered
                            << " covered pixels as the brute-force scan's");
        REQUIRE(resolved >= size * size / 3);
        if (test.refresh > 0) {
            // Issue 12 must-show 4: every pixel the full scan resolves, within 1e-4 of its depth (float
            // rounding of the same costs in another pipeline); and every covered pixel as the brute-force
            // scan's, which the refresh runs.
            CHECK(agree == resolved);
            CHECK(sameAsBrute == covered);
        } else {
            // Without the refresh some are held by a local minimum (measured: 1548 of 1583 with followSteps
            // 0, 1522 with 3, before the refresh existed): the check only says the refresh is what closes it.
            CHECK(agree < resolved);
        }
        requireCleanValidation(scene.runner, *prior.node);
    }
}

TEST_CASE("The still camera's refresh leaves a moving camera's frames as they were",
          "[node][gpu][temporal]") {
    node::NodeSettings off;
    off.temporal.refreshPeriod = 0;
    DefaultAndChanged refreshed(off); // refreshed.other: no refresh
    Scene& scene = refreshed.scene;
    for (float x : kTemporalPath)
        CHECK(
            sameFrame(scene.draw(refreshed.defaults, cameraAt(x)), scene.draw(refreshed.other, cameraAt(x))));
    // A still frame differs (the refresh and the unfiltered prior), so the check above could fail.
    bool anyDifferent = false;
    for (int frame = 0; frame < 3; ++frame)
        anyDifferent =
            anyDifferent || !sameFrame(scene.draw(refreshed.defaults, cameraAt(kTemporalPath.back())),
                                       scene.draw(refreshed.other, cameraAt(kTemporalPath.back())));
    CHECK(anyDifferent);
    requireCleanValidation(scene.runner, *refreshed.defaults.node);
}

TEST_CASE("A moving camera's scan turns draw as scanning around the prior every frame, but for a few pixels",
          "[node][gpu][temporal]") {
    // The map's tiles take turns for the narrow scan (temporal.scanPeriod): off its turn a covered texel
    // keeps its settled prior, for fewer than scanPeriod frames running. Along a path longer than the period
    // the frames differ from scanning every frame (so the turns are used) on a few covered pixels only.
    REQUIRE(node::TemporalSettings{}.scanPeriod > 1);
    node::NodeSettings everyFrame;
    everyFrame.temporal.scanPeriod = 1;
    DefaultAndChanged turns(everyFrame); // turns.other: every texel scans every frame
    Scene& scene = turns.scene;
    int covered = 0;
    int depthOff = 0;  // more than 5 % from scanning every frame in depth
    int colourOff = 0; // more than 4 / 255 in a channel
    int colourFar = 0; // more than 16 / 255
    bool anyDifferent = false;
    for (int step = 0; step <= 8; ++step) { // 4 mm a frame: about half a hypothesis step of parallax
        const node::Camera camera = cameraAt(0.004f * float(step));
        const node::RunnerFrame taking = scene.draw(turns.defaults, camera);
        const node::RunnerFrame scanning = scene.draw(turns.other, camera);
        anyDifferent = anyDifferent || !sameFrame(taking, scanning);
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const float z = viewDepth(camera, scanning.depth, x, y);
                if (z <= 0.0f)
                    continue;
                ++covered;
                depthOff += std::abs(viewDepth(camera, taking.depth, x, y) - z) > 0.05f * z ? 1 : 0;
                float difference = 0.0f;
                for (int c = 0; c < 3; ++c)
                    difference = std::max(difference,
                                          std::abs(taking.colour.at(x, y, c) - scanning.colour.at(x, y, c)));
                colourOff += difference > 4.0f / 255.0f ? 1 : 0;
                colourFar += difference > 16.0f / 255.0f ? 1 : 0;
            }
    }
    // Measured with the default period 8: of 4224 covered, 219 off by 5 % in depth (where the cost curve is
    // flat: the colour is the same), 20 by 4 / 255 in colour, none by 16 / 255 (period 2: 82, 3, 0).
    INFO(covered << " covered pixels: " << depthOff << " more than 5 % off in depth, " << colourOff
                 << " more than 4 / 255 in colour, " << colourFar << " more than 16 / 255");
    CHECK(anyDifferent);
    CHECK(depthOff * 10 <= covered);
    CHECK(colourOff * 100 <= covered);
    CHECK(colourFar * 500 <= covered);
    requireCleanValidation(scene.runner, *turns.defaults.node);
}

namespace {

// Stereo: both eyes in one execute = each eye alone, along the same path (each eye has its history). Two
// instances in one node = the same two as new instances every frame when the prior is off; a streamed asset
// = a resident one.
void checkAlone(bool prior) {
    Scene scene;
    Rig pair(scene.runner, scene.lightField, false);
    Rig alone(scene.runner, scene.lightField, false);
    Rig streamed(scene.runner, scene.lightField, false, 4);
    pair.reset(prior, node::FocusMode::Live);
    std::vector<node::RunnerFrame> both;
    for (float x : kTemporalPath) {
        const node::RunnerView eyes[] = {{cameraAt(x - 0.03f), {{0, 0}, {kSize / 2, kSize}}},
                                         {cameraAt(x + 0.03f), {{kSize / 2, 0}, {kSize / 2, kSize}}}};
        both.push_back(scene.runner.render(*pair.node, eyes));
    }
    for (int eye = 0; eye < 2; ++eye) {
        alone.reset(prior, node::FocusMode::Live);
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
    pair.reset(prior, node::FocusMode::Live, 2);
    streamed.reset(prior, node::FocusMode::Live);
    alone.reset(prior, node::FocusMode::Live);
    for (float x : kTemporalPath) {
        const node::RunnerFrame two = scene.draw(pair, cameraAt(x));
        CHECK(sameFrame(scene.draw(streamed, cameraAt(x)), scene.draw(alone, cameraAt(x))));
        if (!prior) { // nothing carried between frames: new instances draw the same
            alone.reset(false, node::FocusMode::Live, 2);
            CHECK(sameFrame(two, scene.draw(alone, cameraAt(x))));
            alone.reset(false, node::FocusMode::Live);
        }
    }
    requireCleanValidation(scene.runner, *pair.node);
    requireCleanValidation(scene.runner, *streamed.node);
}

} // namespace

TEST_CASE("With the temporal prior, stereo and streamed views draw as each eye and a resident asset alone",
          "[node][gpu][temporal]") {
    checkAlone(true);
}

TEST_CASE("With the temporal prior off, stereo, two instances and streamed views draw as before",
          "[node][gpu][temporal]") {
    checkAlone(false);
}

} // namespace lf::test
