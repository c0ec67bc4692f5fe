#pragma once
// The lenticular interleave as a Vulkan compute pass (interleave.comp); Display/Interleave.hpp states the
// maths and is the CPU reference it matches exactly.
#include "Core/Image.hpp"
#include "Display/Calibration.hpp"
#include "Display/QuiltLayout.hpp"
#include "Gpu/Buffer.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/TimestampQueries.hpp"
#include "Gpu/UploadRing.hpp"

#include <span>

namespace lf::display {

class GpuInterleave {
public:
    explicit GpuInterleave(gpu::Context& context);

    // Records the pass: `quilt` (RGBA8, storage) of `layout` → `panel` (RGBA8, storage, the calibration's
    // screen size). `shifts` holds one float per view (zero-parallax shift, tile px). Leaves both images in
    // GENERAL for compute. Takes one descriptor set from `sets`, the arena of the submission it records into.
    void record(VkCommandBuffer cmd, gpu::Image& quilt, gpu::Image& panel, const QuiltLayout& layout,
                const Calibration& calibration, const gpu::Buffer& shifts, gpu::DescriptorArena& sets);

    // Hostless: uploads the quilt (kept for later calls with the same one) ...
    void setQuilt(const ImageRGBA8& quilt, const QuiltLayout& layout);
    // ... and interleaves it for `calibration`, shifting view i by viewShifts[i] tile px (empty: none).
    ImageRGBA8 interleave(const Calibration& calibration, std::span<const float> viewShifts = {});
    // GPU time of the latest interleave() (the pass alone), ms; 0 without timestamps.
    double lastPassMs() const { return lastPassMs_; }

private:
    gpu::Context& context_;
    gpu::ComputePipeline pipeline_;
    gpu::UploadRing ring_;
    gpu::TimestampQueries timestamps_;
    gpu::DescriptorArena sets_; // interleave()'s
    QuiltLayout layout_;
    gpu::Image quilt_;
    gpu::Image panel_;
    gpu::Buffer shifts_;
    double lastPassMs_ = 0.0;
};

} // namespace lf::display
