// The node's pass timestamps (NodeSettings::passTimestamps, PassTimestamps.hpp): off, a frame has no times;
// on, every pass that ran has a time, the pyramid's coarse pass and the prior's scan are told apart, and the
// environment switch reads as documented.
#include "NodeFixtures.hpp"

#include "Node/PassTimestamps.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <cstdlib>

namespace lf::test {
namespace {

node::Camera frontCamera() {
    return {
        glm::lookAt(glm::vec3(0.0f, 0.0f, 0.3f), glm::vec3(0.0f, 0.0f, -2.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
        node::perspective(0.9f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
}

} // namespace

TEST_CASE("Pass timestamps: none unless asked, then a time for every pass that ran", "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(32, VK_FORMAT_R8G8B8A8_UNORM));
    node::LightFieldSource source(makeSyntheticLightField(layeredScene(32, 32), nodeGrid(32)));
    const node::RunnerView view{frontCamera(), {}};

    SECTION("off by default") {
        auto node = makeNode(runner);
        node::InstanceDesc desc;
        desc.asset = node->createAsset(source);
        node->createInstance(desc);
        runner.render(*node, std::span(&view, 1));
        CHECK_FALSE(node->passTimes(runner.frame()).has_value());
        requireCleanValidation(runner, *node);
    }
    SECTION("on: the pyramid's coarse pass inside the focus time, then the prior's scan") {
        node::NodeSettings settings;
        settings.passTimestamps = true;
        REQUIRE(settings.focus.scan == ScanMethod::Pyramid); // the default live scan: coarse + refinement
        auto node = makeNode(runner, settings);
        node::InstanceDesc desc;
        desc.asset = node->createAsset(source);
        desc.temporalPrior = true;
        node->createInstance(desc);
        runner.render(*node, std::span(&view, 1));
        const auto first = node->passTimes(runner.frame());
        REQUIRE(first.has_value());
        CHECK(first->items == 1);
        CHECK(first->focusMs > 0.0);
        CHECK(first->coarseMs > 0.0);
        CHECK(first->coarseMs <= first->focusMs);
        CHECK(first->priorMs == 0.0); // no prior yet: the full scan
        CHECK(first->fallbackMs == 0.0);
        CHECK(first->compositeMs > 0.0);
        CHECK(first->totalMs() >= first->focusMs + first->compositeMs);
        runner.render(*node, std::span(&view, 1)); // the same pose: the prior holds
        const auto second = node->passTimes(runner.frame());
        REQUIRE(second.has_value());
        CHECK(second->priorMs > 0.0);
        CHECK(second->coarseMs == 0.0);
        CHECK(second->priorMs == second->focusMs);
        CHECK(second->fallbackMs <= second->priorMs); // the fallback dispatch is one of the prior's two
        requireCleanValidation(runner, *node);
    }
}

TEST_CASE("Pass timestamps: LF_NODE_PASS_TIMES turns them on for hosts that read it", "[node]") {
    const char* before = std::getenv("LF_NODE_PASS_TIMES");
    const std::string saved = before ? before : "";
    ::setenv("LF_NODE_PASS_TIMES", "1", 1);
    CHECK(node::passTimesRequestedByEnvironment());
    ::setenv("LF_NODE_PASS_TIMES", "0", 1);
    CHECK_FALSE(node::passTimesRequestedByEnvironment());
    ::unsetenv("LF_NODE_PASS_TIMES");
    CHECK_FALSE(node::passTimesRequestedByEnvironment());
    if (before)
        ::setenv("LF_NODE_PASS_TIMES", saved.c_str(), 1);
}

} // namespace lf::test
