#include "Node/ViewResidency.hpp"

#include "Core/Error.hpp"
#include "Gpu/Transfer.hpp"
#include "Node/SampledArray.hpp"
#include "lf_shaders/Shaders.hpp"
#include "lf_shared.h"

#include <algorithm>
#include <numeric>

namespace lf::node {

namespace {

constexpr VkPipelineStageFlags kShaders =
    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
constexpr VkPipelineStageFlags kCompute = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
constexpr int kFramesOfStaging = 3; // frames in flight whose uploads the staging ring holds

gpu::ComputePipeline makePrepare(const gpu::Context& context, const std::string& name) {
    gpu::ComputePipelineDesc desc;
    desc.spirv = shaders::lf_shaders::spirv("view_prepare");
    desc.bindings = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER}, {1, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE}};
    desc.pushConstantSize = sizeof(shader::ViewPreparePush);
    desc.name = name + " pyramid level";
    return gpu::ComputePipeline(context, desc);
}

} // namespace

ViewResidency::ViewResidency(gpu::Context& context, int width, int height, int viewCount, int slots,
                             const ViewReader& read, const std::string& name, bool levelsOfDetail)
    : context_(&context), name_(name), width_(width), height_(height), viewCount_(viewCount),
      slots_(std::clamp(slots, 1, viewCount)), streaming_(slots_ < viewCount),
      levelsOfDetail_(levelsOfDetail), prepare_(makePrepare(context, name)),
      nearest_(context, gpu::Filter::Nearest, name + " pyramid sampler"), sets_(context, 4, name + " sets"),
      slotOf_(std::size_t(viewCount), -1), neededThisFrame_(std::size_t(viewCount), 0) {
    const VkDeviceSize viewBytes = VkDeviceSize(width) * VkDeviceSize(height) * 4;
    makeImages(slots_);
    viewIn_.assign(std::size_t(slots_), -1);
    lastUse_.assign(std::size_t(slots_), 0);
    if (!streaming()) {
        gpu::UploadRing staging(context, viewBytes * 2 + 256, name + " view staging");
        for (int v = 0; v < viewCount; ++v) {
            gpu::uploadImage(context, staging, image_, std::uint32_t(v), read(v),
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders, VK_ACCESS_SHADER_READ_BIT);
            slotOf_[std::size_t(v)] = v;
            viewIn_[std::size_t(v)] = v;
        }
        uploads_ = std::uint64_t(viewCount);
        std::vector<int> all(static_cast<std::size_t>(viewCount));
        std::iota(all.begin(), all.end(), 0);
        context.submitAndWait([&](VkCommandBuffer cmd) { recordCoarse(cmd, all); });
        return;
    }
    ring_ = gpu::UploadRing(context, viewBytes * VkDeviceSize(slots_) * kFramesOfStaging + 256,
                            name + " view streaming");
    // The arrays start empty; make them shader-readable so a frame that needs nothing new still binds them.
    context.submitAndWait([&](VkCommandBuffer cmd) {
        image_.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders, VK_ACCESS_SHADER_READ_BIT);
        coarse_.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders,
                           VK_ACCESS_SHADER_READ_BIT);
    });
}

void ViewResidency::makeImages(int slots) {
    gpu::ImageDesc views =
        sampledArrayDesc(width_, height_, slots, VK_FORMAT_R8G8B8A8_UNORM, name_ + " views");
    if (levelsOfDetail_) {
        views.mipLevels = ViewLevels::levelsFor(width_, height_);
        views.usage |= VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT; // made and read back
    }
    image_ = gpu::Image(*context_, views);
    gpu::ImageDesc desc;
    desc.width = std::uint32_t(width_ + 1) / 2;
    desc.height = std::uint32_t(height_ + 1) / 2;
    desc.layers = std::uint32_t(slots);
    desc.format = VK_FORMAT_R16G16B16A16_SFLOAT; // the renderer's coarse level's format (same values)
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    desc.arrayView = true;
    desc.name = name_ + " coarse views";
    coarse_ = gpu::Image(*context_, desc);
    const gpu::DescriptorWrite writes[] = {gpu::DescriptorWrite::sampledImage(0, image_, nearest_),
                                           gpu::DescriptorWrite::storageImage(1, coarse_)};
    prepareSet_ = prepare_.allocateSet(sets_, writes);
    if (levelsOfDetail_)
        levels_ = ViewLevels(*context_, image_, name_);
}

void ViewResidency::recordCoarse(VkCommandBuffer cmd, std::span<const int> slots) {
    coarse_.transition(cmd, VK_IMAGE_LAYOUT_GENERAL, kCompute, VK_ACCESS_SHADER_WRITE_BIT);
    recordDownsample(cmd, prepare_, prepareSet_, width_, height_, int(coarse_.width()), int(coarse_.height()),
                     slots);
    coarse_.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders, VK_ACCESS_SHADER_READ_BIT);
    levels_.record(cmd, image_, slots);
}

ResidencyStats ViewResidency::stats() const {
    ResidencyStats stats;
    stats.slots = slots_;
    stats.resident = int(std::count_if(viewIn_.begin(), viewIn_.end(), [](int v) { return v >= 0; }));
    stats.uploads = uploads_;
    stats.lastFrameNeeded = frameNeeded_;
    stats.lastFrameUploads = frameUploads_;
    return stats;
}

void ViewResidency::beginFrame(std::uint64_t frame, std::uint64_t completedFrame) {
    if (frame == frame_ && frame != 0)
        return;
    frame_ = frame;
    frameNeeded_ = 0;
    frameUploads_ = 0;
    std::fill(neededThisFrame_.begin(), neededThisFrame_.end(), 0);
    retired_.collect(completedFrame);
    if (streaming()) {
        ring_.release(completedFrame);
    }
}

int ViewResidency::freeSlot() {
    int best = -1;
    for (int s = 0; s < slots_; ++s) {
        const int view = viewIn_[std::size_t(s)];
        if (view < 0)
            return s;
        if (neededThisFrame_[std::size_t(view)])
            continue;
        if (best < 0 || lastUse_[std::size_t(s)] < lastUse_[std::size_t(best)])
            best = s;
    }
    return best;
}

void ViewResidency::grow(int slots) {
    // A larger array; its slots start empty and this frame's views are uploaded again. The old image may
    // still be read by frames in flight: the node keeps it alive through the frame that replaced it.
    retired_.retire(frame_, std::move(image_));
    retired_.retire(frame_, std::move(coarse_));
    retired_.retire(frame_, std::move(levels_));
    retired_.retire(frame_, std::move(ring_));
    makeImages(slots);
    const VkDeviceSize viewBytes = VkDeviceSize(width_) * VkDeviceSize(height_) * 4;
    ring_ = gpu::UploadRing(*context_, viewBytes * VkDeviceSize(slots) * kFramesOfStaging + 256,
                            name_ + " view streaming");
    slots_ = slots;
    std::fill(slotOf_.begin(), slotOf_.end(), -1);
    viewIn_.assign(std::size_t(slots), -1);
    lastUse_.assign(std::size_t(slots), 0);
}

void ViewResidency::stage(std::span<const int> views, const ViewReader& read) {
    for (int v : views) {
        if (v < 0 || v >= viewCount_)
            fail(Errc::InvalidArgument, name_, ": view index ", v, " outside the grid's ", viewCount_,
                 " views");
        if (!neededThisFrame_[std::size_t(v)]) {
            neededThisFrame_[std::size_t(v)] = 1;
            ++frameNeeded_;
        }
    }
    if (!streaming())
        return;
    std::vector<int> missing(views.begin(), views.end());
    if (frameNeeded_ > slots_) {
        // The new array starts empty: every view this frame needs (earlier calls' too) is staged again.
        staged_.clear();
        grow(std::min(viewCount_, std::max(frameNeeded_, slots_ * 2)));
        missing.clear();
        for (int v = 0; v < viewCount_; ++v)
            if (neededThisFrame_[std::size_t(v)])
                missing.push_back(v);
    }
    for (int v : missing) {
        std::int32_t& slot = slotOf_[std::size_t(v)];
        if (slot < 0) {
            const int s = freeSlot();
            if (s < 0)
                fail(Errc::InvalidArgument, name_, ": no free view slot (", slots_, " slots, ", frameNeeded_,
                     " views needed)");
            const ImageRGBA8 pixels = read(v);
            if (pixels.width != width_ || pixels.height != height_ ||
                pixels.rgba.size() != std::size_t(width_) * std::size_t(height_) * 4)
                fail(Errc::BadAsset, name_, ": view ", v, " is ", pixels.width, "x", pixels.height,
                     ", the asset's views are ", width_, "x", height_);
            const gpu::UploadAllocation staging = ring_.upload(std::as_bytes(std::span(pixels.rgba)));
            if (const int old = viewIn_[std::size_t(s)]; old >= 0)
                slotOf_[std::size_t(old)] = -1;
            viewIn_[std::size_t(s)] = v;
            slot = s;
            ++uploads_;
            ++frameUploads_;
            staged_.push_back({s, staging.buffer, staging.offset});
        }
        lastUse_[std::size_t(slot)] = frame_;
    }
}

void ViewResidency::recordStaged(VkCommandBuffer cmd) {
    if (staged_.empty())
        return;
    std::vector<int> slots;
    for (const StagedUpload& upload : staged_) {
        gpu::recordImageUpload(cmd, upload.buffer, upload.offset, image_, std::uint32_t(upload.slot));
        slots.push_back(upload.slot);
    }
    staged_.clear();
    ring_.endFrame(frame_);
    image_.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders, VK_ACCESS_SHADER_READ_BIT);
    std::sort(slots.begin(), slots.end());
    recordCoarse(cmd, slots);
}

void ViewResidency::abandonStaged() {
    for (const StagedUpload& upload : staged_) {
        const int view = viewIn_[std::size_t(upload.slot)];
        if (view >= 0)
            slotOf_[std::size_t(view)] = -1;
        viewIn_[std::size_t(upload.slot)] = -1;
        --uploads_;
        --frameUploads_;
    }
    staged_.clear();
    ring_.endFrame(frame_); // the staging it took is released with the frame
    std::fill(neededThisFrame_.begin(), neededThisFrame_.end(), 0);
    frameNeeded_ = 0;
}

} // namespace lf::node
