// A measurement, not a check (hidden: CI never runs it): whether yuv_to_rgb.comp and view_prepare.comp, which
// branch on push constants, fall into lavapipe's recompile trap (lf_shared.h, "Control values"). Each case
// dispatches one pipeline with changing push-constant values and prints the wall time of every submission;
// with Mesa's disk cache off a recompile costs 100+ ms, a dispatch of these sizes about 1 ms:
//   MESA_SHADER_CACHE_DISABLE=true LF_DEVICE=cpu build/Tests/Codec/lf_tests_codec '[probe]'
// (docs/benchmarks.md, "The lavapipe recompile trap"). It lives with the codec tests because they link
// both shaders' modules (lf_codec_gpu: lf_gpu and lf_shaders).
#include "CodecFixtures.hpp"

#include "Codec/GpuYuvToRgb.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/GpuTestSupport.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"
#include "lf_shaders/Shaders.hpp"
#include "lf_shared.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <span>

using namespace lf;
using namespace lf::codec;

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

TEST_CASE("recompile probe: yuv_to_rgb.comp over formats and layers", "[.probe]") {
    gpu::ContextOptions options = test::testContextOptions();
    options.validation = false;
    gpu::Context context(options);
    GpuYuvToRgb converter(context);
    const ImageRGBA8& rgb = test::codecViews()[6]; // 64 x 64
    const int n = rgb.width;
    const YuvFrame f420 =
        rgbToYuv(rgb, YuvFormat{ChromaFormat::Yuv420, 8, YuvMatrix::Bt709, YuvRange::Limited});
    const YuvFrame f420x10 =
        rgbToYuv(rgb, YuvFormat{ChromaFormat::Yuv420, 10, YuvMatrix::Bt709, YuvRange::Limited});
    const YuvFrame f444 =
        rgbToYuv(rgb, YuvFormat{ChromaFormat::Yuv444, 8, YuvMatrix::Bt709, YuvRange::Limited});
    gpu::ImageDesc desc;
    desc.width = desc.height = n;
    desc.layers = 4;
    desc.arrayView = true;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    gpu::Image target(context, desc);
    struct Step {
        const char* what;
        const YuvFrame* frame;
        std::uint32_t layer;
    };
    const Step steps[] = {
        {"420 8-bit L0", &f420, 0},     {"420 8-bit L1", &f420, 1},     {"420 8-bit L2", &f420, 2},
        {"420 8-bit L0", &f420, 0},     {"420 10-bit L0", &f420x10, 0}, {"420 10-bit L1", &f420x10, 1},
        {"444 8-bit L0", &f444, 0},     {"444 8-bit L3", &f444, 3},     {"420 8-bit L1", &f420, 1},
        {"420 10-bit L2", &f420x10, 2}, {"444 8-bit L1", &f444, 1},     {"420 8-bit L3", &f420, 3}};
    for (const Step& s : steps) {
        const auto t0 = std::chrono::steady_clock::now();
        converter.convert(*s.frame, YuvMatrix::Bt709, YuvRange::Limited, target, s.layer);
        std::printf("yuv_to_rgb %-14s %8.2f ms\n", s.what, msSince(t0));
    }
}

namespace {

struct PrepareStep {
    const char* what;
    int toYuv, downsample, layer;
};

// view_prepare.comp on 256 x 256 layers, one submission per step, as the node (2x down-sampling of one
// streamed slot at a time: ViewLevels.cpp recordDownsample) and the renderer (YUV copies: GpuRenderer
// scanLevel) dispatch it.
void probeViewPrepare(std::span<const PrepareStep> steps) {
    gpu::ContextOptions options = test::testContextOptions();
    options.validation = false;
    gpu::Context context(options);
    const int n = 256;
    gpu::ComputePipelineDesc pd;
    pd.spirv = shaders::lf_shaders::spirv("view_prepare");
    pd.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
    pd.pushConstantSize = sizeof(shader::ViewPreparePush);
    pd.name = "probe view_prepare";
    gpu::ComputePipeline prepare(context, pd);
    gpu::Sampler nearest(context, gpu::Filter::Nearest, "probe sampler");
    gpu::ImageDesc sd;
    sd.width = sd.height = n;
    sd.layers = 4;
    sd.arrayView = true;
    sd.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    gpu::Image source(context, sd);
    gpu::ImageDesc td;
    td.width = td.height = n;
    td.layers = 4;
    td.arrayView = true;
    td.format = VK_FORMAT_R16G16B16A16_SFLOAT;
    td.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    gpu::Image target(context, td);
    gpu::DescriptorArena sets(context, 1, "probe sets");
    context.submitAndWait([&](VkCommandBuffer cmd) {
        source.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                          VK_ACCESS_SHADER_READ_BIT);
    });
    const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::sampledImage(0, source, nearest),
                                           gpu::DescriptorWrite::storageImage(1, target)};
    const VkDescriptorSet set = prepare.allocateSet(sets, writes);
    for (const PrepareStep& s : steps) {
        shader::ViewPreparePush push{};
        push.sourceSize = {n, n};
        const int size = s.downsample ? n / 2 : n;
        push.targetSize = {size, size};
        push.toYuv = s.toYuv;
        push.downsample = s.downsample;
        push.firstLayer = s.layer;
        const auto t0 = std::chrono::steady_clock::now();
        context.submitAndWait([&](VkCommandBuffer cmd) {
            target.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                              VK_ACCESS_SHADER_WRITE_BIT);
            prepare.dispatch(cmd, set, push, gpu::groupCount(std::uint32_t(size), LF_SCAN_GROUP),
                             gpu::groupCount(std::uint32_t(size), LF_SCAN_GROUP), 1);
        });
        std::printf("view_prepare %-16s %8.2f ms\n", s.what, msSince(t0));
    }
}

} // namespace

TEST_CASE("recompile probe: view_prepare.comp, the node's down-sampling first", "[.probe]") {
    const PrepareStep steps[] = {
        {"down L0 (node)", 0, 1, 0}, {"down L1 (node)", 0, 1, 1}, {"down L2 (node)", 0, 1, 2},
        {"down L0 (node)", 0, 1, 0}, {"down L3 (node)", 0, 1, 3}, {"copy yuv", 1, 0, 0},
        {"copy yuv", 1, 0, 0},       {"down yuv", 1, 1, 0},       {"copy rgb", 0, 0, 0},
        {"down L1 (node)", 0, 1, 1}, {"copy yuv", 1, 0, 1},       {"down L2 (node)", 0, 1, 2}};
    probeViewPrepare(steps);
}

// A copy first: the variant whose inlining would remove the most (the 16-tap loop).
TEST_CASE("recompile probe: view_prepare.comp, a YUV copy first", "[.probe]") {
    const PrepareStep steps[] = {{"copy yuv", 1, 0, 0},       {"copy yuv", 1, 0, 1},
                                 {"copy yuv", 1, 0, 0},       {"copy rgb", 0, 0, 0},
                                 {"down yuv", 1, 1, 0},       {"down L0 (node)", 0, 1, 0},
                                 {"down L1 (node)", 0, 1, 1}, {"down L0 (node)", 0, 1, 0},
                                 {"copy yuv", 1, 0, 0},       {"down L2 (node)", 0, 1, 2}};
    probeViewPrepare(steps);
}
