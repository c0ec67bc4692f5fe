// Streaming views: an asset with fewer GPU slots than views uploads, in the frame's own command buffer, the
// views the frame's rays need, and renders exactly what a fully resident asset renders; the views the camera
// motion will need next are passed to the source to decode ahead.
#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

namespace lf::test {
namespace {

// A light field source that records what the node reads and asks to prefetch.
class RecordingSource final : public node::AssetSource {
public:
    explicit RecordingSource(LightField lightField) : inner_(std::move(lightField)) {}
    const GridMetadata& grid() const override { return inner_.grid(); }
    ImageRGBA8 view(int column, int row) override {
        ++reads;
        return inner_.view(column, row);
    }
    void prefetch(std::span<const int> views) override { prefetched.insert(views.begin(), views.end()); }
    std::string name() const override { return "recording source"; }

    int reads = 0;
    std::set<int> prefetched;

private:
    node::LightFieldSource inner_;
};

struct Pair {
    node::HostlessRunner runner{runnerOptions(64, VK_FORMAT_R8G8B8A8_UNORM)};
    std::unique_ptr<node::LightFieldNode> full = makeNode(runner);
    std::unique_ptr<node::LightFieldNode> streamed = makeNode(runner);
    std::shared_ptr<RecordingSource> source;
    std::shared_ptr<node::NodeAsset> streamedAsset;
};

std::unique_ptr<Pair> makePair() {
    auto pair = std::make_unique<Pair>();
    const LightField lightField = makeSyntheticLightField(layeredScene(64, 64), nodeGrid(64));
    node::LightFieldSource fullSource(lightField);
    node::InstanceDesc desc;
    desc.asset = pair->full->createAsset(fullSource);
    pair->full->createInstance(desc);
    pair->source = std::make_shared<RecordingSource>(lightField);
    node::AssetOptions options;
    options.residentViews = 4; // of 9
    pair->streamedAsset = pair->streamed->createAsset(pair->source, options);
    desc.asset = pair->streamedAsset;
    pair->streamed->createInstance(desc);
    return pair;
}

// A capture camera with half the views' field of view: every point its rays reach (the test scene's depths)
// is seen by its cell's four views, so it needs no view past them.
node::Camera narrowCapture(const GridMetadata& grid, float column, float row) {
    node::Camera camera =
        node::captureCamera(grid, column, row, 0.05f, 50.0f, node::DepthConvention::Standard);
    camera.projection[0][0] *= 2.0f;
    camera.projection[1][1] *= 2.0f;
    return camera;
}

bool sameColour(const node::RunnerFrame& a, const node::RunnerFrame& b) {
    return a.colour.data == b.colour.data && a.depth.data == b.depth.data;
}

} // namespace

TEST_CASE("A streaming asset uploads the views the rays need and renders like a resident one",
          "[node][gpu]") {
    auto pair = makePair();
    const GridMetadata grid = nodeGrid(64);
    REQUIRE(pair->streamedAsset->streaming());
    CHECK(pair->source->reads == 0); // nothing read up front: the asset has its range, views come on demand
    const auto render = [&](node::LightFieldNode& node, const node::Camera& camera) {
        const node::RunnerView view{camera, {}};
        return pair->runner.render(node, std::span(&view, 1));
    };
    const auto capture = [&](float c, float r) {
        return node::captureCamera(grid, c, r, 0.05f, 50.0f, node::DepthConvention::Standard);
    };

    // On the plane in cell (0, 0), with half the views' field of view: its cell's four views.
    const auto narrow = [&](float c, float r) {
        return narrowCapture(grid, c, r);
    };
    CHECK(sameColour(render(*pair->streamed, narrow(0.5f, 0.5f)), render(*pair->full, narrow(0.5f, 0.5f))));
    CHECK(pair->streamed->lastFrameViews().needed == 4);
    CHECK(pair->streamed->lastFrameViews().uploaded == 4);
    render(*pair->streamed, narrow(0.5f, 0.5f));
    CHECK(pair->streamed->lastFrameViews().uploaded == 0); // resident already
    // Cell (1, 1) shares view (1, 1) with cell (0, 0): three uploads, evicting the least recently used.
    CHECK(sameColour(render(*pair->streamed, narrow(1.5f, 1.5f)), render(*pair->full, narrow(1.5f, 1.5f))));
    CHECK(pair->streamed->lastFrameViews().uploaded == 3);
    CHECK(pair->streamedAsset->residency().slots == 4);
    // With the views' own field of view, the points at its image's right and lower borders are seen only by
    // views past the cell (the captured aperture): the cell slides into them, and the frame needs them too.
    CHECK(sameColour(render(*pair->streamed, capture(0.5f, 0.5f)), render(*pair->full, capture(0.5f, 0.5f))));
    CHECK(pair->streamed->lastFrameViews().needed == 9);
    // A camera off the plane whose rays cross every cell: the array grows to hold all nine.
    const node::Camera wide{
        glm::lookAt(glm::vec3(0.0f, 0.0f, 0.5f), glm::vec3(0.0f, 0.0f, -2.0f), glm::vec3(0, 1, 0)),
        node::perspective(1.2f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)};
    CHECK(sameColour(render(*pair->streamed, wide), render(*pair->full, wide)));
    CHECK(pair->streamed->lastFrameViews().needed == 9);
    CHECK(pair->streamedAsset->residency().slots >= 9);
    requireCleanValidation(pair->runner, *pair->streamed);
}

TEST_CASE("The views the camera motion leads to are prefetched", "[node][gpu]") {
    auto pair = makePair();
    const GridMetadata grid = nodeGrid(64);
    // Moving right along row 0.5 in steps of half a cell: frame 3 will be in cell (1, 0).
    for (float column : {0.3f, 0.8f}) {
        const node::RunnerView view{narrowCapture(grid, column, 0.5f), {}};
        pair->runner.render(*pair->streamed, std::span(&view, 1));
    }
    CHECK(pair->streamed->lastFrameViews().prefetched == 2);
    CHECK(pair->source->prefetched == std::set<int>{2, 5}); // column 2 of rows 0 and 1
    requireCleanValidation(pair->runner, *pair->streamed);
}

} // namespace lf::test
