// execute plans everything that can fail before it records: an execute that throws (here: a view its
// source cannot read, on the second of two streamed instances) has recorded no command into the host's
// command buffer, and the next frame draws exactly what a node that never failed draws.
//
// The node records through its own function table, loaded from the vkGetInstanceProcAddr the host hands
// it, so the test hands it one that counts every vkCmd* call the node makes.
#include "Core/Error.hpp"
#include "NodeFixtures.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <catch2/catch.hpp>

#include <cstring>

namespace lf::test {
namespace {

using Catch::Matchers::Contains;

namespace counting {

int commands = 0; // vkCmd* calls through the counting table
PFN_vkGetInstanceProcAddr realGetInstanceProcAddr = nullptr;
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr;

template <typename Pfn, typename Tag>
struct Counted;
template <typename R, typename... A, typename Tag>
struct Counted<R(VKAPI_PTR*)(A...), Tag> {
    static inline R(VKAPI_PTR* real)(A...) = nullptr;
    static R VKAPI_CALL call(A... args) {
        ++commands;
        return real(args...);
    }
};

#define LF_TEST_TAG(name)                                                                                    \
    struct Tag_##name {};
LF_VK_DEVICE_FUNCTIONS(LF_TEST_TAG)
LF_VK_INSTANCE_OPTIONAL_FUNCTIONS(LF_TEST_TAG)
#undef LF_TEST_TAG

// Every vkCmd* function of the node's tables, wrapped; the rest passed through.
PFN_vkVoidFunction wrap(const char* name, PFN_vkVoidFunction real) {
    if (!real || std::strncmp(name, "vkCmd", 5) != 0)
        return real;
#define LF_TEST_WRAP(fn)                                                                                     \
    if (std::strcmp(name, #fn) == 0) {                                                                       \
        using C = Counted<PFN_##fn, Tag_##fn>;                                                               \
        C::real = reinterpret_cast<PFN_##fn>(real);                                                          \
        return reinterpret_cast<PFN_vkVoidFunction>(&C::call);                                               \
    }
    LF_VK_DEVICE_FUNCTIONS(LF_TEST_WRAP)
    LF_VK_INSTANCE_OPTIONAL_FUNCTIONS(LF_TEST_WRAP)
#undef LF_TEST_WRAP
    FAIL("the node loads " << name << ", which the counting table does not wrap");
    return real;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getDeviceProcAddr(VkDevice device, const char* name) {
    return wrap(name, realGetDeviceProcAddr(device, name));
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL getInstanceProcAddr(VkInstance instance, const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) {
        realGetDeviceProcAddr =
            reinterpret_cast<PFN_vkGetDeviceProcAddr>(realGetInstanceProcAddr(instance, name));
        return reinterpret_cast<PFN_vkVoidFunction>(&getDeviceProcAddr);
    }
    return wrap(name, realGetInstanceProcAddr(instance, name));
}

} // namespace counting

// Views of column 2 cannot be read while `failing` is set.
class FlakySource final : public node::AssetSource {
public:
    explicit FlakySource(LightField lightField) : inner_(std::move(lightField)) {}
    const GridMetadata& grid() const override { return inner_.grid(); }
    ImageRGBA8 view(int column, int row) override {
        if (failing && column == 2)
            fail(Errc::BadAsset, "flaky source: cannot read view (", column, ", ", row, ")");
        return inner_.view(column, row);
    }
    std::string name() const override { return "flaky source"; }
    bool failing = true;

private:
    node::LightFieldSource inner_;
};

} // namespace

TEST_CASE("An execute that fails has recorded nothing, and the next frame draws as if it never had",
          "[node][gpu]") {
    node::HostlessRunner runner(runnerOptions(64, VK_FORMAT_R8G8B8A8_UNORM));
    gpu::HostVulkan host = runner.hostVulkan();
    counting::realGetInstanceProcAddr = host.getInstanceProcAddr;
    host.getInstanceProcAddr = &counting::getInstanceProcAddr;
    node::LightFieldNode node(host, testContextOptions().log);
    node.compile(runner.compileDesc());
    auto reference = makeNode(runner); // the same scene on a node that never fails

    const LightField lightField = makeSyntheticLightField(layeredScene(32, 32), nodeGrid(32));
    node::AssetOptions streamed;
    streamed.residentViews = 4; // of 9
    const auto good = std::make_shared<node::LightFieldSource>(lightField);
    const auto flaky = std::make_shared<FlakySource>(lightField);
    // Two windows side by side, streamed: the first plans and stages its views, the second fails.
    node::InstanceDesc left;
    left.asset = node.createAsset(good, streamed);
    left.model = glm::translate(glm::mat4(1.0f), glm::vec3(-0.15f, 0.0f, 0.0f));
    node::InstanceDesc right = left;
    right.asset = node.createAsset(flaky, streamed);
    right.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.15f, 0.0f, 0.0f));
    node.createInstance(left);
    node.createInstance(right);
    left.asset = reference->createAsset(good, streamed);
    right.asset = reference->createAsset(std::make_shared<node::LightFieldSource>(lightField), streamed);
    reference->createInstance(left);
    reference->createInstance(right);

    const node::RunnerView view{
        {glm::lookAt(glm::vec3(0.0f, 0.0f, 0.6f), glm::vec3(0.0f, 0.0f, -2.0f), glm::vec3(0.0f, 1.0f, 0.0f)),
         node::perspective(0.9f, 1.0f, 0.05f, 50.0f, node::DepthConvention::Standard)},
        {}};
    counting::commands = 0;
    CHECK_THROWS_WITH(runner.render(node, std::span(&view, 1)),
                      Contains("flaky source: cannot read view (2,"));
    CHECK(counting::commands == 0);
    CHECK(node.pendingDestructions() == 0);

    flaky->failing = false;
    counting::commands = 0;
    const node::RunnerFrame recovered = runner.render(node, std::span(&view, 1));
    CHECK(counting::commands > 0); // the counting table does see what the node records
    const node::RunnerFrame expected = runner.render(*reference, std::span(&view, 1));
    CHECK(recovered.colour.data == expected.colour.data);
    CHECK(recovered.depth.data == expected.depth.data);
    // The failed frame's uploads were forgotten: both nodes uploaded the same views.
    CHECK(left.asset->residency().uploads == node.instanceDesc(1).asset->residency().uploads);
    CHECK(right.asset->residency().uploads == node.instanceDesc(2).asset->residency().uploads);
    requireCleanValidation(runner, node);
    requireNoValidationErrors(reference->context());
}

} // namespace lf::test
