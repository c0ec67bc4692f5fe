#pragma once
// The depth-of-field post-effect on the GPU (depth_of_field.comp, thesis Alg. 5): a horizontal pass from
// the colour image into a scratch image and a vertical pass back. Render/DepthOfFieldBlur.hpp is the
// CPU reference and states the formula.
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Descriptors.hpp"
#include "Gpu/Image.hpp"
#include "Render/DepthOfFieldBlur.hpp"

namespace lf {

class GpuDepthOfField {
public:
    explicit GpuDepthOfField(const gpu::Context& context);

    // Records both passes (their sets from `sets`); `colour` (rgba32f storage) holds the blurred image
    // afterwards. `map` is the focus map the synthesis read (any size up to the colour's).
    void record(VkCommandBuffer cmd, const DefocusKernel& kernel, gpu::Image& map, gpu::Image& colour,
                gpu::DescriptorArena& sets);

private:
    gpu::Image& scratch(const gpu::Image& colour);
    const gpu::Context& context_;
    gpu::ComputePipeline blur_;
    gpu::Image scratch_; // the horizontal pass's result, kept between renders
};

} // namespace lf
