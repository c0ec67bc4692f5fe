#include "Runner/HostlessRunner.hpp"

#include "Core/Error.hpp"
#include "Gpu/Barriers.hpp"
#include "Gpu/Buffer.hpp"
#include "Gpu/Transfer.hpp"

namespace lf::node {

namespace {

constexpr VkPipelineStageFlags kFragmentTests =
    VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags kDepthAccess =
    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
constexpr VkAccessFlags kColourAccess =
    VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;

enum Stamp : std::uint32_t { kNodeBegin, kNodeEnd, kStampCount };

gpu::Image makeTarget(const gpu::Context& context, const RunnerOptions& options, bool depth) {
    gpu::ImageDesc desc;
    desc.width = options.width;
    desc.height = options.height;
    desc.format = depth ? options.depthFormat : options.colourFormat;
    desc.usage = (depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    desc.name = depth ? "lf::node runner depth" : "lf::node runner colour";
    return gpu::Image(context, desc);
}

// The declared states of the node's targets (LightFieldNode::reflect); recorded again after any write so
// the next user waits for it.
void toAttachmentStates(VkCommandBuffer cmd, gpu::Image& colour, gpu::Image& depth) {
    colour.transition(cmd, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                      VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, kColourAccess);
    depth.transition(cmd, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests, kDepthAccess);
}

} // namespace

HostlessRunner::HostlessRunner(const RunnerOptions& options)
    : options_(options), context_(options.context), timestamps_(context_, kStampCount) {
    if (options.width == 0 || options.height == 0)
        fail(Errc::InvalidArgument, "runner: target size ", options.width, " x ", options.height,
             " is empty");
    colour_ = makeTarget(context_, options_, false);
    depth_ = makeTarget(context_, options_, true);
    occluderPass_ =
        gpu::RenderPass(context_, gpu::RenderPassDesc::drawOver(options.colourFormat, options.depthFormat,
                                                                "lf::node runner occluders"));
    const VkImageView views[] = {colour_.view(), depth_.view()};
    occluderFramebuffer_ = gpu::Framebuffer(context_, occluderPass_, views, options.width, options.height);
}

HostlessRunner::~HostlessRunner() = default;

gpu::HostVulkan HostlessRunner::hostVulkan() const {
    return gpu::hostVulkanOf(context_);
}

CompileDesc HostlessRunner::compileDesc() const {
    return {options_.colourFormat, options_.depthFormat, options_.depth};
}

void HostlessRunner::record(LightFieldNode& node, std::span<const ViewTarget> targets,
                            std::span<const Occluder> occluders, std::uint64_t frame) {
    const gpu::DeviceFunctions& vk = context_.vk();
    context_.submitAndWait([&](VkCommandBuffer cmd) {
        timestamps_.reset(cmd);
        colour_.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_ACCESS_TRANSFER_WRITE_BIT);
        depth_.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                          VK_ACCESS_TRANSFER_WRITE_BIT);
        VkClearColorValue clearColour{};
        for (int i = 0; i < 4; ++i)
            clearColour.float32[i] = options_.clearColour[i];
        const VkImageSubresourceRange colourRange{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vk.vkCmdClearColorImage(cmd, colour_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &clearColour, 1,
                                &colourRange);
        const VkClearDepthStencilValue clearDepth{options_.depth == DepthConvention::Standard ? 1.0f : 0.0f,
                                                  0};
        const VkImageSubresourceRange depthRange{gpu::aspectOf(options_.depthFormat), 0, 1, 0, 1};
        vk.vkCmdClearDepthStencilImage(cmd, depth_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                       &clearDepth, 1, &depthRange);
        toAttachmentStates(cmd, colour_, depth_);
        if (!occluders.empty()) {
            occluderPass_.begin(cmd, occluderFramebuffer_.handle(),
                                {{0, 0}, {options_.width, options_.height}});
            for (const Occluder& o : occluders) {
                VkClearAttachment clears[2]{};
                clears[0].aspectMask = VK_IMAGE_ASPECT_COLOR_BIT;
                clears[0].colorAttachment = 0;
                for (int i = 0; i < 4; ++i)
                    clears[0].clearValue.color.float32[i] = o.colour[i];
                clears[1].aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
                clears[1].clearValue.depthStencil = {o.depth, 0};
                const VkClearRect rect{{{o.x, o.y}, {std::uint32_t(o.width), std::uint32_t(o.height)}}, 0, 1};
                vk.vkCmdClearAttachments(cmd, 2, clears, 1, &rect);
            }
            occluderPass_.end(cmd);
            colour_.assumeState({VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                 VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, kColourAccess});
            depth_.assumeState(
                {VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests, kDepthAccess});
            toAttachmentStates(cmd, colour_, depth_);
        }
        timestamps_.write(cmd, kNodeBegin, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT);
        ExecuteContext execute;
        execute.commandBuffer = cmd;
        execute.frame = frame;
        execute.completedFrame = frame - 1; // every earlier frame was waited for
        execute.views = targets;
        node.execute(execute);
        timestamps_.write(cmd, kNodeEnd);
        // The node leaves its targets in the declared states; they were written.
        colour_.assumeState({VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                             VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, kColourAccess});
        depth_.assumeState({VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, kFragmentTests, kDepthAccess});
    });
}

RunnerFrame HostlessRunner::render(LightFieldNode& node, std::span<const RunnerView> views,
                                   std::span<const Occluder> occluders) {
    std::vector<ViewTarget> targets;
    for (const RunnerView& view : views) {
        ViewTarget target;
        target.camera = view.camera;
        target.colour = colour_.view();
        target.depth = depth_.view();
        target.extent = {options_.width, options_.height};
        target.viewport = view.viewport;
        targets.push_back(target);
    }
    const std::uint64_t frame = ++frame_;
    // A frame that throws while recording is never submitted: its transitions did not happen.
    const gpu::ImageState colourBefore = colour_.state();
    const gpu::ImageState depthBefore = depth_.state();
    try {
        record(node, targets, occluders, frame);
    } catch (...) {
        colour_.assumeState(colourBefore);
        depth_.assumeState(depthBefore);
        throw;
    }
    RunnerFrame result;
    result.nodeMs = timestamps_.elapsedMs(kNodeBegin, kNodeEnd).value_or(0.0);
    result.colour = gpu::readbackFloat(context_, colour_);
    result.depth = readbackDepth(context_, depth_);
    return result;
}

ImageF readbackDepth(gpu::Context& context, gpu::Image& depth) {
    if (depth.format() != VK_FORMAT_D32_SFLOAT)
        fail(Errc::InvalidArgument, "readbackDepth: only D32_SFLOAT is read back, the image has format ",
             int(depth.format()));
    const VkDeviceSize bytes = VkDeviceSize(depth.width()) * depth.height() * sizeof(float);
    gpu::Buffer staging(context, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryKind::Readback,
                                  "lf::node depth readback"});
    const gpu::ImageState before = depth.state();
    context.submitAndWait([&](VkCommandBuffer cmd) {
        depth.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_ACCESS_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        region.imageExtent = {depth.width(), depth.height(), 1};
        context.vk().vkCmdCopyImageToBuffer(cmd, depth.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                            staging.handle(), 1, &region);
        gpu::bufferBarrier(context.vk(), cmd, staging.handle(), VK_PIPELINE_STAGE_TRANSFER_BIT,
                           VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
        if (before.layout != VK_IMAGE_LAYOUT_UNDEFINED)
            depth.transition(cmd, before.layout, before.stage, before.access);
    });
    ImageF result(int(depth.width()), int(depth.height()), 1);
    staging.read(std::as_writable_bytes(std::span(result.data)));
    return result;
}

} // namespace lf::node
