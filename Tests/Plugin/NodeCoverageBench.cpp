// Benchmark, not a test (hidden tag, never run by ctest): where the node's GPU time goes, pass by pass, at
// poses of equal coverage (straight on, yawed, pitched) and at poses that cover nothing (the window behind
// the camera, seen from behind, off-screen), plus the time an instance that covers no pixel adds beside one
// that does (issue 11, must-show 4). Poses and configurations take turns within each repeat (lavapipe's speed
// drifts over minutes on a shared machine); medians are reported.
//
//   LF_DEVICE=cpu LF_BENCH_ASSET=build/Content/scenes/depth_study_capture/lightfield LF_BENCH_REPEAT=7
//   LF_BENCH_CSV=out/node_coverage.csv build/Tests/Plugin/lf_tests_node "[.bench-coverage]"
#include "NodeFixtures.hpp"

#include "Asset/LightFieldLoader.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace lf::test {
namespace {

struct Pose {
    const char* name;
    glm::vec3 eye;
    float yawDegrees;
    float pitchDegrees;
};

node::Camera poseCamera(const Pose& pose, float aspect) {
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(pose.yawDegrees), glm::vec3(0, 1, 0)) *
                           glm::rotate(glm::mat4(1.0f), glm::radians(pose.pitchDegrees), glm::vec3(1, 0, 0));
    const glm::vec3 forward = glm::vec3(turn * glm::vec4(0, 0, -1, 0));
    return {glm::lookAt(pose.eye, pose.eye + forward, glm::vec3(0, 1, 0)),
            node::perspective(glm::radians(40.0f), aspect, 0.05f, 100.0f, node::DepthConvention::Standard)};
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

struct Row {
    explicit Row(std::string rowName) : name(std::move(rowName)) {}
    std::string name;
    int covered = 0;
    std::vector<double> node, focus, filter, composite;
};

} // namespace

TEST_CASE("node GPU time by pass at poses of equal and of no coverage", "[.bench-coverage]") {
    const char* asset = std::getenv("LF_BENCH_ASSET");
    if (!asset)
        FAIL("set LF_BENCH_ASSET to a light field folder (e.g. "
             "build/Content/scenes/depth_study_capture/lightfield)");
    const int repeats =
        std::getenv("LF_BENCH_REPEAT") ? std::max(1, std::atoi(std::getenv("LF_BENCH_REPEAT"))) : 5;
    node::RunnerOptions options = runnerOptions(128, VK_FORMAT_R8G8B8A8_UNORM);
    options.width = 320;
    options.height = 180;
    options.context.validation = false; // timing: no layer in the way
    node::HostlessRunner runner(options);
    node::NodeSettings settings;
    settings.passTimestamps = true;
    node::LightFieldNode node(runner.hostVulkan(), gpu::LogCallback{}, settings);
    node.compile(runner.compileDesc());
    node::LightFieldSource source(loadLightField(asset));
    node::InstanceDesc desc;
    desc.asset = node.createAsset(source);
    node::InstanceId covering = node.createInstance(desc);

    const Pose poses[] = {{"0.8 m, straight", {0, 0, 0.8f}, 0, 0}, {"0.8 m, yaw 3", {0, 0, 0.8f}, 3, 0},
                          {"0.8 m, pitch 3", {0, 0, 0.8f}, 0, 3},  {"0.4 m, straight", {0, 0, 0.4f}, 0, 0},
                          {"0.4 m, yaw 3", {0, 0, 0.4f}, 3, 0},    {"behind camera", {0, 0, 0.8f}, 180, 0},
                          {"from behind", {0, 0, -0.8f}, 180, 0},  {"off-screen", {0, 0, 0.8f}, 60, 0}};
    const float aspect = 320.0f / 180.0f;
    std::vector<Row> rows;
    for (const Pose& pose : poses)
        rows.emplace_back(pose.name);
    // Four more instances placed behind the camera: a frame with those alone shows what an instance that
    // covers no pixel costs (no pass is recorded for it).
    Row empty("4 instances, none seen");
    const glm::mat4 behindCamera = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2.0f)) *
                                   glm::rotate(glm::mat4(1.0f), glm::radians(180.0f), glm::vec3(0, 1, 0));
    for (int r = 0; r < repeats + 1;
         ++r) { // the first round warms up (pipelines, first touch) and is dropped
        for (std::size_t p = 0; p < std::size(poses); ++p) {
            const node::RunnerView view{poseCamera(poses[p], aspect), {}};
            const node::RunnerFrame frame = runner.render(node, std::span(&view, 1));
            const auto times = node.passTimes(runner.frame());
            if (r == 0)
                continue;
            Row& row = rows[p];
            row.covered = int(std::count_if(frame.depth.data.begin(), frame.depth.data.end(),
                                            [](float d) { return d < 1.0f; }));
            row.node.push_back(frame.nodeMs);
            row.focus.push_back(times ? times->focusMs : 0.0);
            row.filter.push_back(times ? times->filterMs : 0.0);
            row.composite.push_back(times ? times->compositeMs : 0.0);
        }
        const node::RunnerView view{poseCamera(poses[0], aspect), {}};
        std::vector<node::InstanceId> hidden;
        node::InstanceDesc away = desc;
        away.model = behindCamera;
        for (int i = 0; i < 4; ++i)
            hidden.push_back(node.createInstance(away));
        node.destroyInstance(covering, runner.frame()); // it sits this frame out
        const node::RunnerFrame frame = runner.render(node, std::span(&view, 1));
        if (r > 0)
            empty.node.push_back(frame.nodeMs);
        for (node::InstanceId id : hidden)
            node.destroyInstance(id, runner.frame());
        covering = node.createInstance(desc);
    }
    std::printf("\nnode GPU time, median of %d (ms), 320 x 180, %s\n", repeats, asset);
    std::printf("%-22s %8s %9s %9s %9s %9s %12s\n", "pose", "covered", "node", "focus", "filter", "composite",
                "ms per Mpx");
    std::ofstream csv;
    if (const char* path = std::getenv("LF_BENCH_CSV")) {
        csv.open(path);
        csv << "pose,covered_px,node_ms,focus_ms,filter_ms,composite_ms,ms_per_covered_mpx\n";
    }
    for (const Row& row : rows) {
        const double perMpx = row.covered > 0 ? median(row.node) / (row.covered * 1e-6) : 0.0;
        std::printf("%-22s %8d %9.2f %9.2f %9.2f %9.2f %12.0f\n", row.name.c_str(), row.covered,
                    median(row.node), median(row.focus), median(row.filter), median(row.composite), perMpx);
        if (csv)
            csv << row.name << ',' << row.covered << ',' << median(row.node) << ',' << median(row.focus)
                << ',' << median(row.filter) << ',' << median(row.composite) << ',' << perMpx << '\n';
    }
    std::printf("%-22s %8d %9.3f   (each: %.3f ms; goal <= 0.3 ms per instance that covers no pixel)\n",
                empty.name.c_str(), 0, median(empty.node), median(empty.node) / 4.0);
    if (csv)
        csv << empty.name << ",0," << median(empty.node) << ",,,,\n";
}

} // namespace lf::test
