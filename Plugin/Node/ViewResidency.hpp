#pragma once
// Which of an asset's views are on the GPU. Either every view (uploaded once, no streaming), or a fixed
// number of slots of one 2D array image filled on demand: each frame the node asks for the views its rays
// need; missing ones are read from the asset source (a `.lfa` source decodes them through its view cache)
// and uploaded in the frame's own command buffer, into slots whose views the frame does not need (least
// recently used first). The shaders find a view's slot through a per-frame table (view index -> layer).
// Each slot also holds the view's pyramid level (2x down-sampled with the [1 3 3 1]/8 kernel, as
// Shaders/view_prepare.comp makes it for the renderer), made on the GPU right after the view's upload, so the
// live scan's coarse pass samples it like the renderer's; with level of detail, the view array has mip levels
// (ViewLevels), made right after it.
#include "Core/Image.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"
#include "Gpu/UploadRing.hpp"
#include "Node/DeferredDestruction.hpp"
#include "Node/ViewLevels/ViewLevels.hpp"

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace lf::node {

struct ResidencyStats {
    int slots = 0;             // views the GPU array holds
    int resident = 0;          // slots holding a view
    std::uint64_t uploads = 0; // views uploaded since creation (initial uploads included)
    int lastFrameNeeded = 0;   // views the latest frame's rays needed (all instances and cameras)
    int lastFrameUploads = 0;  // of those, uploaded during that frame
};

class ViewResidency {
public:
    using ViewReader = std::function<ImageRGBA8(int view)>; // view index = row * columns + column

    ViewResidency() = default;
    // slots == viewCount: every view uploaded now (hostless submission). Fewer: streamed on demand.
    // `levelsOfDetail`: give the view array its mip levels (ViewLevels), made for every slot at upload.
    ViewResidency(gpu::Context& context, int width, int height, int viewCount, int slots,
                  const ViewReader& read, const std::string& name, bool levelsOfDetail = false);

    // Views are read on demand (made with fewer slots than views; stays so after the array grows).
    bool streaming() const { return streaming_; }
    const gpu::Image& image() const { return image_; }
    const gpu::Image& coarse() const { return coarse_; }       // the slots' pyramid levels (RGBA16F)
    int levelCount() const { return int(image_.mipLevels()); } // the view array's mip levels (1 without LOD)
    ResidencyStats stats() const;

    // Starts a frame: frees staging of completed frames, resets the per-frame counters.
    void beginFrame(std::uint64_t frame, std::uint64_t completedFrame);
    // Plan time (records nothing): makes `views` resident for this frame. Missing views are read through
    // `read` into staging memory and given slots; the array grows when the frame needs more views than
    // slots. Throws when a read fails (call abandonStaged then).
    void stage(std::span<const int> views, const ViewReader& read);
    // Record time: the uploads staged since the last call and their pyramid levels, into `cmd` (outside a
    // render pass), leaving both arrays ready for the shaders. Commands only.
    void recordStaged(VkCommandBuffer cmd);
    // The frame whose views were staged is not recorded: the slots given to them become empty again.
    void abandonStaged();
    // The view -> layer table (−1: not resident), as the shaders read it.
    std::span<const std::int32_t> slotTable() const { return slotOf_; }

private:
    int freeSlot(); // an empty slot, or the least recently used one not needed this frame; −1 if none
    void grow(int slots);
    void makeImages(int slots);                                         // the view and coarse arrays, empty
    void recordCoarse(VkCommandBuffer cmd, std::span<const int> slots); // pyramid levels of those slots

    gpu::Context* context_ = nullptr;
    std::string name_;
    int width_ = 0;
    int height_ = 0;
    int viewCount_ = 0;
    int slots_ = 0;
    bool streaming_ = false;
    gpu::Image image_;
    gpu::Image coarse_;
    bool levelsOfDetail_ = false;
    ViewLevels levels_;
    gpu::ComputePipeline prepare_; // view_prepare.comp
    gpu::Sampler nearest_;
    gpu::DescriptorArena sets_; // prepareSet_ and those of the arrays before a grow(), never reset
    VkDescriptorSet prepareSet_ = VK_NULL_HANDLE; // image_ -> coarse_; one per pair of arrays
    gpu::UploadRing ring_;
    std::vector<std::int32_t> slotOf_;   // per view
    std::vector<int> viewIn_;            // per slot: its view, or −1
    std::vector<std::uint64_t> lastUse_; // per slot: the frame that last needed it
    std::uint64_t frame_ = 0;
    std::uint64_t uploads_ = 0;
    int frameNeeded_ = 0;
    int frameUploads_ = 0;
    std::vector<char> neededThisFrame_; // per view
    struct StagedUpload {
        int slot;
        VkBuffer buffer;
        VkDeviceSize offset;
    };
    std::vector<StagedUpload> staged_; // since the last recordStaged
    DeferredDestruction retired_;      // arrays and staging replaced by grow(), kept for frames in flight
};

} // namespace lf::node
