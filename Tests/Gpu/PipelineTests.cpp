#include "GpuTestSupport.hpp"

#include "Core/Error.hpp"
#include "Gpu/Barriers.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"
#include "Gpu/Transfer.hpp"
#include "TestShared.h"
#include "lf_gpu_test_shaders/Shaders.hpp"

#include <cstring>
#include <vector>

using namespace lf;
using namespace lf::gpu;
namespace testShaders = lf::shaders::lf_gpu_test_shaders;

TEST_CASE("ComputePipeline: spec constants and push constants reach the shader", "[gpu][pipeline]") {
    Context context(test::testContextOptions());
    const std::uint32_t width = 19;
    const std::uint32_t height = 11;
    const std::uint32_t scale = 3;
    const float factor = 0.5f;

    ComputePipeline pipeline(context,
                             {testShaders::spirv("fill_pattern"),
                              {SpecConstant::fromUint(0, scale), SpecConstant::fromFloat(1, factor)},
                              {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                              sizeof(test::PatternPush),
                              "fill_pattern"});
    Image image(context,
                {width, height, 1, VK_FORMAT_R32G32B32A32_SFLOAT,
                 VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, false, "pattern image"});
    Buffer values(context, {width * height * sizeof(std::uint32_t),
                            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                            MemoryKind::DeviceLocal, "pattern values"});
    const DescriptorWrite writes[] = {DescriptorWrite::storageImage(0, image),
                                      DescriptorWrite::storageBuffer(1, values)};
    DescriptorArena sets(context, 2, "pattern sets");
    const VkDescriptorSet set = pipeline.allocateSet(sets, writes);

    const test::PatternPush push{width, height, 1000, 0.25f};
    context.submitAndWait([&](VkCommandBuffer cmd) {
        image.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_ACCESS_SHADER_WRITE_BIT);
        pipeline.dispatch(cmd, set, push, groupCount(width, TEST_GROUP_SIZE),
                          groupCount(height, TEST_GROUP_SIZE));
        bufferBarrier(context.vk(), cmd, values.handle(), VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                      VK_ACCESS_SHADER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                      VK_ACCESS_TRANSFER_READ_BIT);
    });

    const std::vector<std::byte> bytes = readbackBuffer(context, values);
    std::vector<std::uint32_t> words(width * height);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    const ImageF result = readbackFloat(context, image);
    REQUIRE(result.channels == 4);
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x) {
            const std::uint32_t index = y * width + x;
            const std::uint32_t expected = index * scale + 1000;
            REQUIRE(words[index] == expected);
            const float* texel = result.pixel(static_cast<int>(x), static_cast<int>(y));
            REQUIRE(texel[0] == static_cast<float>(x));
            REQUIRE(texel[1] == static_cast<float>(y));
            REQUIRE(texel[2] ==
                    static_cast<float>(expected) * factor + 0.25f); // exact: small integers and halves
            REQUIRE(texel[3] == 1.0f);
        }
    CHECK(image.state().layout == VK_IMAGE_LAYOUT_GENERAL);
    test::requireNoValidationErrors(context);
}

TEST_CASE("ComputePipeline: sampling a 2D array layer returns the uploaded view", "[gpu][pipeline][image]") {
    Context context(test::testContextOptions());
    UploadRing ring(context, 1 << 16);
    const std::uint32_t width = 21;
    const std::uint32_t height = 13;
    Image views(context, {width, height, 2, VK_FORMAT_R8G8B8A8_UNORM,
                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, false, "views"});
    ImageRGBA8 layer1(static_cast<int>(width), static_cast<int>(height));
    for (int y = 0; y < layer1.height; ++y)
        for (int x = 0; x < layer1.width; ++x) {
            std::uint8_t* p = layer1.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(x * 11);
            p[1] = static_cast<std::uint8_t>(y * 17);
            p[2] = static_cast<std::uint8_t>(x ^ y);
        }
    uploadImage(context, ring, views, 0, ImageRGBA8(static_cast<int>(width), static_cast<int>(height)));
    uploadImage(context, ring, views, 1, layer1);

    Sampler sampler(context, Filter::Nearest, "nearest");
    Image output(context, {width, height, 1, VK_FORMAT_R32G32B32A32_SFLOAT,
                           VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, false, "sampled"});
    ComputePipeline pipeline(
        context, {testShaders::spirv("sample_array"),
                  {},
                  {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}},
                  sizeof(test::SamplePush),
                  "sample_array"});
    const DescriptorWrite writes[] = {DescriptorWrite::sampledImage(0, views, sampler),
                                      DescriptorWrite::storageImage(1, output)};
    DescriptorArena sets(context, 1, "sample sets");
    const VkDescriptorSet set = pipeline.allocateSet(sets, writes);

    context.submitAndWait([&](VkCommandBuffer cmd) {
        output.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                          VK_ACCESS_SHADER_WRITE_BIT);
        pipeline.dispatch(cmd, set, test::SamplePush{width, height, 1, 0}, groupCount(width, TEST_GROUP_SIZE),
                          groupCount(height, TEST_GROUP_SIZE));
    });
    const ImageF result = readbackFloat(context, output);
    for (int y = 0; y < layer1.height; ++y)
        for (int x = 0; x < layer1.width; ++x)
            for (int c = 0; c < 4; ++c)
                REQUIRE(result.at(x, y, c) == Approx(layer1.pixel(x, y)[c] / 255.0f).margin(1e-6));
    test::requireNoValidationErrors(context);
}

TEST_CASE("ComputePipeline: bad input is rejected before it reaches the driver", "[gpu][pipeline]") {
    Context context(test::testContextOptions());
    const std::vector<std::uint32_t> garbage = {1, 2, 3, 4, 5, 6};
    CHECK_THROWS_WITH(ComputePipeline(context, {garbage, {}, {}, 0, "garbage"}),
                      Catch::Contains("'garbage': the code is not SPIR-V"));
    CHECK_THROWS_WITH(ComputePipeline(context, {testShaders::spirv("fill_pattern"), {}, {}, 6, "odd push"}),
                      Catch::Contains("push-constant size 6 must be a multiple of 4"));

    ComputePipeline pipeline(context,
                             {testShaders::spirv("fill_pattern"),
                              {},
                              {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}, {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}},
                              sizeof(test::PatternPush),
                              "fill_pattern"});
    const std::uint32_t tooShort = 7;
    CHECK_THROWS_WITH(context.submitAndWait(
                          [&](VkCommandBuffer cmd) { pipeline.dispatch(cmd, VK_NULL_HANDLE, tooShort, 1); }),
                      Catch::Contains("4 bytes of push constants, the layout has 16"));
    test::requireNoValidationErrors(context);
}
