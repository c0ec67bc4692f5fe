// The camera path, node rig and scene the temporal tests share (the prior and the colour history): small
// frames of a layered window seen from a camera that steps sideways, so every check is exact equality or a
// count over the frame on lavapipe.
#pragma once

#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace lf::test {

constexpr int kTemporalSize = 32;

// A camera 0.3 m in front of the window, `x` m to the right, looking at the grid's centre.
inline node::Camera cameraAt(float x, float y = 0.0f) {
    return {glm::lookAt(glm::vec3(x, y, 0.3f), glm::vec3(0.0f, 0.0f, -2.0f), glm::vec3(0, 1, 0)),
            node::perspective(0.9f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
}

// 8 mm steps: about a hypothesis step of parallax for the nearest layer per frame (at 32 px).
inline const std::vector<float> kTemporalPath{0.008f, 0.016f, 0.024f};

// A node, its asset and the instances drawn now. A new instance has no history, so replacing the instances
// makes the next frame start afresh.
struct TemporalRig {
    std::unique_ptr<node::LightFieldNode> node;
    std::shared_ptr<node::NodeAsset> asset;
    std::vector<node::InstanceId> instances;

    TemporalRig(node::HostlessRunner& runner, const LightField& lightField,
                const node::AssetOptions& options = {}, const node::NodeSettings& settings = {})
        : node(makeNode(runner, settings)) {
        asset = node->createAsset(std::make_shared<node::LightFieldSource>(lightField), options);
    }

    // Replaces the instances with `count` new ones side by side, each set up by `configure`.
    void replaceInstances(int count, const std::function<void(node::InstanceDesc&)>& configure) {
        for (node::InstanceId id : instances)
            node->destroyInstance(id, 0);
        instances.clear();
        for (int i = 0; i < count; ++i) {
            node::InstanceDesc desc;
            desc.asset = asset;
            desc.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.12f * float(i), 0.0f, 0.0f));
            configure(desc);
            instances.push_back(node->createInstance(desc));
        }
    }
};

struct TemporalScene {
    explicit TemporalScene(int size = kTemporalSize)
        : lightField(makeSyntheticLightField(layeredScene(size, size), nodeGrid(size))),
          runner(runnerOptions(size)) {}
    LightField lightField;
    node::HostlessRunner runner;

    node::RunnerFrame draw(TemporalRig& rig, const node::Camera& camera, bool cut = false) {
        const node::RunnerView view{camera, {}};
        return runner.render(*rig.node, std::span(&view, 1), {}, cut);
    }
};

inline bool sameFrame(const node::RunnerFrame& a, const node::RunnerFrame& b) {
    return a.colour.data == b.colour.data && a.depth.data == b.depth.data;
}

} // namespace lf::test
