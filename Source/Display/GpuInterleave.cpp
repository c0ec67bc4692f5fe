#include "Display/GpuInterleave.hpp"

#include "Core/Error.hpp"
#include "Display/Interleave.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/Transfer.hpp"
#include "lf_display_shaders/Shaders.hpp"

#include <vector>

namespace lf::display {
namespace {

constexpr VkPipelineStageFlags kCompute = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
constexpr VkDeviceSize kRingBytes = 4u << 20; // larger quilts stage through a temporary buffer

gpu::ComputePipeline makePipeline(const gpu::Context& context) {
    gpu::ComputePipelineDesc desc;
    desc.spirv = shaders::lf_display_shaders::spirv("interleave");
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                     {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE},
                     {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER}};
    desc.pushConstantSize = sizeof(shader::InterleavePush);
    desc.name = "interleave";
    return gpu::ComputePipeline(context, desc);
}

gpu::Image makeImage(const gpu::Context& context, int width, int height, VkImageUsageFlags usage,
                     const char* name) {
    const std::uint32_t maxSide = context.limits().maxImageDimension2D;
    if (std::uint32_t(width) > maxSide || std::uint32_t(height) > maxSide)
        fail(Errc::Unsupported, "an image of ", width, "x", height, " px exceeds the device's ", maxSide,
             " px limit");
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(width);
    desc.height = std::uint32_t(height);
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT | usage;
    desc.name = name;
    return gpu::Image(context, desc);
}

} // namespace

GpuInterleave::GpuInterleave(gpu::Context& context)
    : context_(context), pipeline_(makePipeline(context)),
      ring_(context, kRingBytes, "lf::GpuInterleave ring"), timestamps_(context, 2),
      sets_(context, 1, "lf::GpuInterleave descriptor sets") {
    gpu::BufferDesc desc;
    desc.size = sizeof(float) * kMaxQuiltViews;
    desc.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    desc.memory = gpu::MemoryKind::Upload;
    desc.name = "lf::GpuInterleave view shifts";
    shifts_ = gpu::Buffer(context, desc);
}

void GpuInterleave::record(VkCommandBuffer cmd, gpu::Image& quilt, gpu::Image& panel,
                           const QuiltLayout& layout, const Calibration& calibration,
                           const gpu::Buffer& shifts, gpu::DescriptorArena& sets) {
    const shader::InterleavePush push = interleaveConstants(layout, calibration);
    if (quilt.width() != std::uint32_t(layout.width) || quilt.height() != std::uint32_t(layout.height))
        fail(Errc::InvalidArgument, "interleave: the quilt image is ", quilt.width(), "x", quilt.height(),
             " px, its layout says ", layout.width, "x", layout.height);
    if (panel.width() != std::uint32_t(push.screenSize.x) ||
        panel.height() != std::uint32_t(push.screenSize.y))
        fail(Errc::InvalidArgument, "interleave: the panel image is ", panel.width(), "x", panel.height(),
             " px, the calibration's ", push.screenSize.x, "x", push.screenSize.y);
    if (shifts.size() < sizeof(float) * std::size_t(push.views))
        fail(Errc::InvalidArgument, "interleave: the shift buffer holds fewer than ", push.views, " views");
    quilt.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_READ_BIT);
    panel.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
    const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::storageImage(0, quilt),
                                           gpu::DescriptorWrite::storageImage(1, panel),
                                           gpu::DescriptorWrite::storageBuffer(2, shifts)};
    pipeline_.dispatch(cmd, pipeline_.allocateSet(sets, writes), push,
                       gpu::groupCount(std::uint32_t(push.screenSize.x), LF_DISPLAY_GROUP),
                       gpu::groupCount(std::uint32_t(push.screenSize.y), LF_DISPLAY_GROUP));
}

void GpuInterleave::setQuilt(const ImageRGBA8& quilt, const QuiltLayout& layout) {
    validate(layout);
    if (quilt.width != layout.width || quilt.height != layout.height)
        fail(Errc::InvalidArgument, "quilt image is ", quilt.width, "x", quilt.height,
             " px, its layout says ", layout.width, "x", layout.height);
    if (!quilt_.valid() || quilt_.width() != std::uint32_t(quilt.width) ||
        quilt_.height() != std::uint32_t(quilt.height))
        quilt_ = makeImage(context_, quilt.width, quilt.height, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                           "lf::GpuInterleave quilt");
    gpu::uploadImage(context_, ring_, quilt_, 0, quilt, VK_IMAGE_LAYOUT_GENERAL, kCompute,
                     VK_ACCESS_SHADER_READ_BIT);
    layout_ = layout;
}

ImageRGBA8 GpuInterleave::interleave(const Calibration& calibration, std::span<const float> viewShifts) {
    if (!quilt_.valid())
        fail(Errc::InvalidArgument, "GpuInterleave::interleave before setQuilt");
    if (!viewShifts.empty() && int(viewShifts.size()) != layout_.viewCount())
        fail(Errc::InvalidArgument, "interleave: ", viewShifts.size(), " view shifts for ",
             layout_.viewCount(), " views");
    std::vector<float> shifts(std::size_t(layout_.viewCount()), 0.0f);
    std::copy(viewShifts.begin(), viewShifts.end(), shifts.begin());
    shifts_.write(std::as_bytes(std::span(shifts)));
    if (!panel_.valid() || panel_.width() != std::uint32_t(calibration.screenWidth) ||
        panel_.height() != std::uint32_t(calibration.screenHeight))
        panel_ = makeImage(context_, calibration.screenWidth, calibration.screenHeight,
                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT, "lf::GpuInterleave panel");
    sets_.reset();
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        timestamps_.reset(cmd);
        timestamps_.write(cmd, 0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        record(cmd, quilt_, panel_, layout_, calibration, shifts_, sets_);
        timestamps_.write(cmd, 1);
    });
    lastPassMs_ = timestamps_.elapsedMs(0, 1).value_or(0.0);
    return gpu::readbackRGBA8(context_, panel_);
}

} // namespace lf::display
