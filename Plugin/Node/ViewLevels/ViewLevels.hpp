#pragma once
// The views' level-of-detail chain (issue 12 item 3): the mip levels 1 .. kLevels − 1 of the view array
// itself (RGBA8, level l of max(1, size >> l) texels), each made from the level above with the [1 3 3 1]/8
// down-sampling (Shaders/view_prepare.comp; the CPU reference is Render/CpuSampling's `downsampled`), on the
// GPU in the command buffer that uploads the views (streamed slots included).
//
// The shaders sample the array with textureLod at the level whose texels match the target pixel's footprint
// (view_levels.glsl): one texture read per sample, as without the chain, so a distant proxy samples
// pre-filtered views instead of aliasing (on lavapipe at 1.1-1.5x the cost of full-resolution sampling:
// docs/benchmarks.md). An asset made without the chain has one level and samples it exactly as before.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lf::node {

// Records view_prepare.comp's 2x down-sampling of the layers `slots` (sorted) from `set`'s source (of
// sourceWidth x sourceHeight) into its target of targetWidth x targetHeight: one dispatch per run of
// consecutive slots (the whole array when every view is resident). The target must be in GENERAL layout.
void recordDownsample(VkCommandBuffer cmd, const gpu::ComputePipeline& prepare, VkDescriptorSet set,
                      int sourceWidth, int sourceHeight, int targetWidth, int targetHeight,
                      std::span<const int> slots);

class ViewLevels {
public:
    // Levels of the whole chain, level 0 included (LF_NODE_VIEW_LEVELS in node_shared.h, checked where both
    // are seen); fewer for views too small to halve that often.
    static constexpr int kLevels = 5;
    static std::uint32_t levelsFor(int width, int height);

    ViewLevels() = default;
    // The sets that make `views`' levels (an array made with levelsFor(...) mip levels and storage usage).
    ViewLevels(const gpu::Context& context, const gpu::Image& views, const std::string& name);

    bool valid() const { return !sets_.empty(); }
    // Records levels 1.. of `slots` (sorted) from level 0, which must hold them; leaves the whole array
    // shader-readable by the compute and fragment stages.
    void record(VkCommandBuffer cmd, gpu::Image& views, std::span<const int> slots);

private:
    gpu::ComputePipeline prepare_; // view_prepare.comp writing RGBA8, one set per level
    gpu::Sampler nearest_;
    gpu::DescriptorArena arena_;        // the sets below, made once and never reset
    std::vector<VkDescriptorSet> sets_; // level l − 1 -> level l, for l = 1 ..
};

// Device memory of an image's mip levels beyond level 0 (8-bit RGBA).
std::uint64_t levelBytes(const gpu::Image& views);

} // namespace lf::node
