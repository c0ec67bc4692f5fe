#include "Node/ViewResidency.hpp"

#include "Core/Error.hpp"
#include "Gpu/Transfer.hpp"
#include "Node/SampledArray.hpp"

#include <algorithm>

namespace lf::node {

namespace {

constexpr VkPipelineStageFlags kShaders =
    VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
constexpr int kFramesOfStaging = 3; // frames in flight whose uploads the staging ring holds

} // namespace

ViewResidency::ViewResidency(gpu::Context& context, int width, int height, int viewCount, int slots,
                             const ViewReader& read, const std::string& name)
    : context_(&context), name_(name), width_(width), height_(height), viewCount_(viewCount),
      slots_(std::clamp(slots, 1, viewCount)), slotOf_(std::size_t(viewCount), -1),
      neededThisFrame_(std::size_t(viewCount), 0) {
    const VkDeviceSize viewBytes = VkDeviceSize(width) * VkDeviceSize(height) * 4;
    image_ = makeSampledArray(context, width, height, slots_, VK_FORMAT_R8G8B8A8_UNORM, name + " views");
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
        return;
    }
    ring_ = gpu::UploadRing(context, viewBytes * VkDeviceSize(slots_) * kFramesOfStaging + 256,
                            name + " view streaming");
    // The array starts empty; make it shader-readable so a frame that needs nothing new still binds it.
    context.submitAndWait([&](VkCommandBuffer cmd) {
        image_.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders, VK_ACCESS_SHADER_READ_BIT);
    });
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
    retired_.retire(frame_, std::move(ring_));
    image_ = makeSampledArray(*context_, width_, height_, slots, VK_FORMAT_R8G8B8A8_UNORM, name_ + " views");
    const VkDeviceSize viewBytes = VkDeviceSize(width_) * VkDeviceSize(height_) * 4;
    ring_ = gpu::UploadRing(*context_, viewBytes * VkDeviceSize(slots) * kFramesOfStaging + 256,
                            name_ + " view streaming");
    slots_ = slots;
    std::fill(slotOf_.begin(), slotOf_.end(), -1);
    viewIn_.assign(std::size_t(slots), -1);
    lastUse_.assign(std::size_t(slots), 0);
}

void ViewResidency::require(VkCommandBuffer cmd, std::span<const int> views, const ViewReader& read) {
    for (int v : views) {
        if (v < 0 || v >= viewCount_)
            fail(name_, ": view index ", v, " outside the grid's ", viewCount_, " views");
        if (!neededThisFrame_[std::size_t(v)]) {
            neededThisFrame_[std::size_t(v)] = 1;
            ++frameNeeded_;
        }
    }
    if (!streaming())
        return;
    if (frameNeeded_ > slots_)
        grow(std::min(viewCount_, std::max(frameNeeded_, slots_ * 2)));
    bool uploaded = false;
    for (int v : views) {
        std::int32_t& slot = slotOf_[std::size_t(v)];
        if (slot < 0) {
            const int s = freeSlot();
            if (s < 0)
                fail(name_, ": no free view slot (", slots_, " slots, ", frameNeeded_, " views needed)");
            if (const int old = viewIn_[std::size_t(s)]; old >= 0)
                slotOf_[std::size_t(old)] = -1;
            gpu::recordUploadRGBA8(cmd, ring_, image_, std::uint32_t(s), read(v));
            viewIn_[std::size_t(s)] = v;
            slot = s;
            ++uploads_;
            ++frameUploads_;
            uploaded = true;
        }
        lastUse_[std::size_t(slot)] = frame_;
    }
    if (uploaded) {
        ring_.endFrame(frame_);
        image_.transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, kShaders, VK_ACCESS_SHADER_READ_BIT);
    }
}

} // namespace lf::node
