// The descriptor arena every pass takes its sets from (Gpu/Descriptors.hpp): sets of any layout, a new pool
// when the current ones are full (counted by the arena itself, the same on every driver), pools kept across
// reset(), and sets that work in a dispatch.
#include "GpuTestSupport.hpp"

#include "Gpu/Check.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Transfer.hpp"
#include "TestShared.h"
#include "lf_gpu_test_shaders/Shaders.hpp"

#include <set>
#include <vector>

using namespace lf;
using namespace lf::gpu;

namespace {

// A descriptor set layout of `bindings` alone (no pipeline layout, so no per-stage limit applies).
class SetLayout {
public:
    SetLayout(const Context& context, std::vector<BindingDesc> bindings)
        : context_(context), bindings_(std::move(bindings)) {
        std::vector<VkDescriptorSetLayoutBinding> entries;
        for (const BindingDesc& b : bindings_)
            entries.push_back({b.binding, b.type, b.count, VK_SHADER_STAGE_COMPUTE_BIT, nullptr});
        VkDescriptorSetLayoutCreateInfo info{};
        info.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
        info.bindingCount = std::uint32_t(entries.size());
        info.pBindings = entries.data();
        check(context.vk().vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout_),
              "test set layout");
    }
    ~SetLayout() { context_.vk().vkDestroyDescriptorSetLayout(context_.device(), layout_, nullptr); }
    SetLayout(const SetLayout&) = delete;
    SetLayout& operator=(const SetLayout&) = delete;

    VkDescriptorSet allocateFrom(DescriptorArena& arena) const { return arena.allocate(layout_, bindings_); }

private:
    const Context& context_;
    std::vector<BindingDesc> bindings_;
    VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
};

} // namespace

TEST_CASE("DescriptorArena: sets of several layouts, a new pool when one is full, pools kept across reset",
          "[gpu][descriptors]") {
    Context context(test::testContextOptions());
    const SetLayout images(context,
                           {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}});
    const SetLayout sampled(
        context, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER}});
    DescriptorArena arena(context, 4, "arena test");
    CHECK(arena.poolCount() == 0); // nothing made before it is needed

    std::set<VkDescriptorSet> first;
    for (int i = 0; i < 10; ++i)
        first.insert((i % 2 ? sampled : images).allocateFrom(arena));
    CHECK(first.size() == 10);
    CHECK(arena.poolCount() == 3); // 4 sets a pool

    arena.reset();
    for (int i = 0; i < 10; ++i)
        (i % 2 ? sampled : images).allocateFrom(arena);
    CHECK(arena.poolCount() == 3); // a steady submission makes no pool

    // A set with more descriptors of one type than a pool holds (4 sets × 8) gets a pool sized for it; the
    // smaller sets after it still fill the first pools.
    arena.reset();
    const SetLayout wide(context, {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 40}});
    CHECK(wide.allocateFrom(arena) != VK_NULL_HANDLE);
    CHECK(arena.poolCount() == 4);
    for (int i = 0; i < 8; ++i)
        images.allocateFrom(arena);
    CHECK(arena.poolCount() == 4);
    test::requireNoValidationErrors(context);
}

TEST_CASE("DescriptorArena: a set allocated after reset() is written and dispatched like the first",
          "[gpu][descriptors]") {
    Context context(test::testContextOptions());
    const std::uint32_t width = 7;
    const std::uint32_t height = 5;
    ComputePipeline pipeline(context,
                             {lf::shaders::lf_gpu_test_shaders::spirv("fill_pattern"),
                              {SpecConstant::fromUint(0, 1), SpecConstant::fromFloat(1, 1.0f)},
                              {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                              sizeof(test::PatternPush),
                              "arena fill"});
    Image image(context,
                {width, height, 1, VK_FORMAT_R32G32B32A32_SFLOAT,
                 VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, false, "arena image"});
    Buffer values(context, {width * height * sizeof(std::uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            MemoryKind::DeviceLocal, "arena values"});
    const DescriptorWrite writes[] = {DescriptorWrite::storageImage(0, image),
                                      DescriptorWrite::storageBuffer(1, values)};
    DescriptorArena arena(context, 1, "arena fill sets");
    for (const std::uint32_t offset : {100u, 200u}) {
        arena.reset(); // the previous submission has completed: its set is reused for this one
        const VkDescriptorSet set = pipeline.allocateSet(arena, writes);
        context.submitAndWait([&](VkCommandBuffer cmd) {
            image.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                             VK_ACCESS_SHADER_WRITE_BIT);
            pipeline.dispatch(cmd, set, test::PatternPush{width, height, offset, 0.0f},
                              groupCount(width, TEST_GROUP_SIZE), groupCount(height, TEST_GROUP_SIZE));
        });
        const ImageF written = readbackFloat(context, image);
        for (int y = 0; y < int(height); ++y)
            for (int x = 0; x < int(width); ++x)
                REQUIRE(written.at(x, y, 2) == float(y * int(width) + x + int(offset)));
    }
    CHECK(arena.poolCount() == 1);
    test::requireNoValidationErrors(context);
}
