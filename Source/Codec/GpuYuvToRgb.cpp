#include "Codec/GpuYuvToRgb.hpp"

#include "Codec/YuvConversion.hpp"
#include "Core/Error.hpp"
#include "lf_shaders/Shaders.hpp"
#include "yuv_to_rgb.h"

#include <cstring>

namespace lf::codec {

namespace {

namespace sh = lf::shader;

constexpr VkPipelineStageFlags kCompute = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;

size_t bytesPerSample(const YuvFrame& frame) {
    return frame.bitDepth > 8 ? 2 : 1;
}

size_t planeSamples(const YuvFrame& frame, int plane) {
    return size_t(frame.planeWidth(plane)) * size_t(frame.planeHeight(plane));
}

gpu::ComputePipeline makePipeline(const gpu::Context& context) {
    gpu::ComputePipelineDesc desc;
    desc.spirv = shaders::lf_shaders::spirv("yuv_to_rgb");
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
    desc.pushConstantSize = sizeof(sh::YuvToRgbPush);
    desc.name = "lf::codec::GpuYuvToRgb";
    return gpu::ComputePipeline(context, desc);
}

sh::YuvToRgbPush pushFor(const YuvFrame& frame, YuvMatrix matrix, YuvRange range, std::uint32_t layer) {
    const YuvToRgbTransform t = yuvToRgbTransform(matrix, range, frame.bitDepth);
    sh::YuvToRgbPush push{};
    push.scales = {t.yOffset, t.yScale, t.cOffset, t.cScale};
    push.rowR = {t.matrix[0][0], t.matrix[0][1], t.matrix[0][2], 0.0f};
    push.rowG = {t.matrix[1][0], t.matrix[1][1], t.matrix[1][2], 0.0f};
    push.rowB = {t.matrix[2][0], t.matrix[2][1], t.matrix[2][2], 0.0f};
    push.size = {frame.width, frame.height};
    push.chromaSize = {frame.planeWidth(1), frame.planeHeight(1)};
    push.uOffset = std::uint32_t(planeSamples(frame, 0));
    push.vOffset = std::uint32_t(planeSamples(frame, 0) + planeSamples(frame, 1));
    push.sixteenBit = frame.bitDepth > 8 ? 1u : 0u;
    push.layer = layer;
    return push;
}

} // namespace

GpuYuvToRgb::GpuYuvToRgb(gpu::Context& context)
    : context_(context), pipeline_(makePipeline(context)), sets_(context, 1, "lf::codec::GpuYuvToRgb sets") {}

std::size_t GpuYuvToRgb::stagedBytes(const YuvFrame& frame) {
    const size_t bytes = (planeSamples(frame, 0) + 2 * planeSamples(frame, 1)) * bytesPerSample(frame);
    return (bytes + 3) / 4 * 4;
}

void GpuYuvToRgb::stage(const YuvFrame& frame, std::span<std::byte> destination) {
    validateFrame(frame);
    if (destination.size() < stagedBytes(frame)) {
        fail(Errc::InvalidArgument, "staging ", stagedBytes(frame), " bytes of YUV planes into a ",
             destination.size(), "-byte buffer");
    }
    std::byte* out = destination.data();
    for (int plane = 0; plane < 3; ++plane) {
        const size_t bytes = planeSamples(frame, plane) * bytesPerSample(frame);
        const void* source = frame.bitDepth > 8 ? static_cast<const void*>(frame.planes16[plane].data())
                                                : static_cast<const void*>(frame.planes8[plane].data());
        std::memcpy(out, source,
                    bytes); // little-endian hosts: 16-bit samples are already the shader's layout
        out += bytes;
    }
    std::memset(out, 0, size_t(destination.data() + stagedBytes(frame) - out));
}

void GpuYuvToRgb::record(VkCommandBuffer cmd, const gpu::Buffer& planes, VkDeviceSize offset,
                         const YuvFrame& frame, YuvMatrix matrix, YuvRange range, gpu::Image& target,
                         std::uint32_t layer, gpu::DescriptorArena& sets) {
    if (target.format() != VK_FORMAT_R8G8B8A8_UNORM || !(target.usage() & VK_IMAGE_USAGE_STORAGE_BIT) ||
        target.viewType() != VK_IMAGE_VIEW_TYPE_2D_ARRAY) {
        fail(Errc::InvalidArgument,
             "YUV -> RGB target must be an R8G8B8A8_UNORM storage image with a 2D-array view");
    }
    if (target.width() != std::uint32_t(frame.width) || target.height() != std::uint32_t(frame.height) ||
        layer >= target.layers()) {
        fail(Errc::InvalidArgument, "YUV -> RGB: a ", frame.width, " x ", frame.height,
             " frame does not fit layer ", layer, " of a ", target.width(), " x ", target.height(), " x ",
             target.layers(), " image");
    }
    if (offset % 4 != 0 || offset + stagedBytes(frame) > planes.size()) {
        fail(Errc::InvalidArgument, "YUV -> RGB: planes at offset ", offset, " do not fit the ",
             planes.size(), "-byte buffer");
    }
    target.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
    const gpu::DescriptorWrite writes[] = {
        gpu::DescriptorWrite::storageBuffer(0, planes, offset, stagedBytes(frame)),
        gpu::DescriptorWrite::storageImage(1, target),
    };
    const VkDescriptorSet set = pipeline_.allocateSet(sets, writes);
    pipeline_.dispatch(cmd, set, pushFor(frame, matrix, range, layer),
                       gpu::groupCount(std::uint32_t(frame.width), LF_YUV_GROUP),
                       gpu::groupCount(std::uint32_t(frame.height), LF_YUV_GROUP));
}

void GpuYuvToRgb::convert(const YuvFrame& frame, YuvMatrix matrix, YuvRange range, gpu::Image& target,
                          std::uint32_t layer) {
    const size_t bytes = stagedBytes(frame);
    if (!staging_.valid() || staging_.size() < bytes) {
        staging_ = gpu::Buffer(context_, {VkDeviceSize(bytes), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                          gpu::MemoryKind::Upload, "lf::codec::GpuYuvToRgb planes"});
    }
    stage(frame, staging_.bytes());
    sets_.reset();
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        record(cmd, staging_, 0, frame, matrix, range, target, layer, sets_);
        target.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
    });
}

} // namespace lf::codec
