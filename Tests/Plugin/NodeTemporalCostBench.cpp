// Benchmark, not a test (hidden tag, never run by ctest): what one steady frame of a moving camera costs the
// node's focus pass with the full live scan, with the temporal prior and with precomputed focus (issue 12,
// must-show 3), pass by pass, and the CPU time execute() takes to record it. The camera slides sideways in
// front of the window at 24 fps steps; the three configurations are separate nodes that take turns frame by
// frame (lavapipe's speed drifts over minutes on a shared machine); medians over the frames after the first
// two (the prior needs one frame of history; the first frames compile) are reported.
//
//   LF_DEVICE=cpu LF_BENCH_ASSET=build/Content/scenes/depth_study_capture/lightfield LF_BENCH_FRAMES=12
//   LF_BENCH_SIZE=128 build/Tests/Plugin/lf_tests_node "[.bench-temporal]"
#include "NodeFixtures.hpp"

#include "Asset/LightFieldLoader.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace lf::test {
namespace {

int envInt(const char* name, int fallback) {
    const char* value = std::getenv(name);
    return value ? std::max(1, std::atoi(value)) : fallback;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

struct Config {
    const char* name;
    node::FocusMode mode;
    bool prior;
    std::unique_ptr<node::LightFieldNode> node;
    std::vector<double> focus, total, cpu;
};

} // namespace

TEST_CASE("node focus cost per steady frame: full scan, temporal prior, precomputed", "[.bench-temporal]") {
    const char* asset = std::getenv("LF_BENCH_ASSET");
    if (!asset)
        FAIL("set LF_BENCH_ASSET to a light field folder (e.g. "
             "build/Content/scenes/depth_study_capture/lightfield)");
    const int frames = envInt("LF_BENCH_FRAMES", 12);
    const int size = envInt("LF_BENCH_SIZE", 128);
    node::RunnerOptions options = runnerOptions(size, VK_FORMAT_R8G8B8A8_UNORM);
    options.context.validation = false; // timing: no layer in the way
    node::HostlessRunner runner(options);
    node::LightFieldSource source(loadLightField(asset));
    node::NodeSettings settings;
    settings.passTimestamps = true;
    Config configs[] = {{"full scan", node::FocusMode::Live, false, nullptr, {}, {}, {}},
                        {"temporal prior", node::FocusMode::Live, true, nullptr, {}, {}, {}},
                        {"precomputed", node::FocusMode::Precomputed, false, nullptr, {}, {}, {}}};
    for (Config& c : configs) {
        c.node = std::make_unique<node::LightFieldNode>(runner.hostVulkan(), gpu::LogCallback{}, settings);
        c.node->compile(runner.compileDesc());
        node::AssetOptions assetOptions;
        assetOptions.computeCellMaps = c.mode == node::FocusMode::Precomputed;
        node::InstanceDesc desc;
        desc.asset = c.node->createAsset(source, assetOptions);
        desc.focus = c.mode;
        desc.temporalPrior = c.prior;
        c.node->createInstance(desc);
    }
    const float step = 0.004f; // m a frame: 0.1 m/s sideways at 24 fps
    for (int k = 0; k < frames; ++k) {
        const float x = -0.5f * step * float(frames) + step * float(k);
        const node::Camera camera{
            glm::lookAt(glm::vec3(x, 0.0f, 0.5f), glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0, 1, 0)),
            node::perspective(0.9f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
        const node::RunnerView view{camera, {}};
        for (Config& c : configs) {
            const auto start = std::chrono::steady_clock::now();
            runner.render(*c.node, std::span(&view, 1));
            const double wallMs =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            const auto times = c.node->passTimes(runner.frame());
            std::printf("frame %2d %-15s focus %9.2f ms  node %9.2f ms  render wall %9.2f ms\n", k, c.name,
                        times ? times->focusMs : -1.0, times ? times->totalMs() : -1.0, wallMs);
            if (k < 2)
                continue;
            c.focus.push_back(times ? times->focusMs : 0.0);
            c.total.push_back(times ? times->totalMs() : 0.0);
            c.cpu.push_back(wallMs);
        }
    }
    std::printf("\nmedian of frames 2..%d, %d x %d, %s\n%-15s %10s %10s %12s %14s\n", frames - 1, size, size,
                asset, "focus", "focus ms", "node ms", "render wall", "focus / full");
    for (const Config& c : configs)
        std::printf("%-15s %10.2f %10.2f %12.2f %14.2f\n", c.name, median(c.focus), median(c.total),
                    median(c.cpu), median(c.focus) / std::max(median(configs[0].focus), 1e-9));
}

} // namespace lf::test
