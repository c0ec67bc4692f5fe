#pragma once
// The views' level-of-detail chain beyond their coarse level (issue 12 item 3): level 0 is the view array
// (RGBA8), level 1 its coarse level (RGBA16F at half size, which the pyramid scan also uses), and levels
// 2 .. kMaxViewLevels − 1 are made here, each from the level above with the same [1 3 3 1]/8 down-sampling
// (Shaders/view_prepare.comp; the CPU reference is Render/CpuSampling's `downsampled`). They are made on the
// GPU in the command buffer that uploads the views (streamed slots included), right after the coarse level.
//
// The shaders pick a level per sample from the target pixel's footprint in the views (view_levels.glsl), so a
// distant proxy samples pre-filtered views instead of aliasing; an asset made without the chain samples
// level 0 only, exactly as before.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/Sampler.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>

namespace lf::node {

// Records view_prepare.comp's 2x down-sampling of the layers `slots` (sorted) from `set`'s source (of
// sourceWidth x sourceHeight) into `target`: one dispatch per run of consecutive slots (the whole array when
// every view is resident). The target must be in GENERAL layout.
void recordDownsample(VkCommandBuffer cmd, const gpu::ComputePipeline& prepare, VkDescriptorSet set,
                      int sourceWidth, int sourceHeight, const gpu::Image& target,
                      std::span<const int> slots);

class ViewLevels {
public:
    // Levels of the whole chain (LF_NODE_VIEW_LEVELS in node_shared.h, checked where both are seen) and
    // those made here: 2 .. kLevels − 1.
    static constexpr int kLevels = 5;
    static constexpr int kMadeLevels = kLevels - 2;

    ViewLevels() = default;
    // Empty images for every slot of `coarse` (level 1).
    ViewLevels(const gpu::Context& context, const gpu::Image& coarse, const std::string& name);

    bool valid() const { return levels_[0].valid(); }
    // Records the levels of `slots` (sorted), reading level 1, which must be shader-readable; leaves every
    // level shader-readable by the compute and fragment stages.
    void record(VkCommandBuffer cmd, std::span<const int> slots);
    // Level 2 + i, or `fallback` (any array of the right kind: the coarse level) when there is no chain, so
    // a pass binds the same layout either way.
    const gpu::Image& level(int i, const gpu::Image& fallback) const;
    std::uint64_t bytes() const; // device memory of levels 2 and beyond

private:
    gpu::ComputePipeline prepare_; // view_prepare.comp, one set per level
    gpu::Sampler nearest_;
    std::array<gpu::Image, kMadeLevels> levels_;
    gpu::DescriptorArena arena_; // the sets below, made once and never reset
    std::array<VkDescriptorSet, kMadeLevels> sets_{};
    int width1_ = 0; // level 1's size
    int height1_ = 0;
};

} // namespace lf::node
