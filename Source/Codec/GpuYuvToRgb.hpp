#pragma once
// YUV -> RGB on the GPU (Shaders/yuv_to_rgb.comp): a decoded view's planes are uploaded as they are
// (1.5 bytes per pixel for 8-bit 4:2:0 instead of 4 for RGBA) and converted into a layer of an RGBA8
// array image, e.g. the renderer's view array. Matrix and range come from the stream's metadata.
#include "Codec/CodecTypes.hpp"
#include "Gpu/Buffer.hpp"
#include "Gpu/ComputePipeline.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"

#include <cstddef>
#include <span>

namespace lf::codec {

class GpuYuvToRgb {
public:
    // `context` must outlive the converter.
    explicit GpuYuvToRgb(gpu::Context& context);

    // Bytes the packed planes of `frame` take in a staging buffer (rounded up to whole 32-bit words).
    static std::size_t stagedBytes(const YuvFrame& frame);
    // Packs the planes of `frame` into `destination` (at least stagedBytes(frame) bytes).
    static void stage(const YuvFrame& frame, std::span<std::byte> destination);

    // Records the conversion of planes staged at `offset` of `planes` (a storage buffer) with the shape of
    // `frame` into `layer` of `target` (R8G8B8A8_UNORM, storage usage, 2D-array view). Transitions the
    // target to GENERAL for the write; the caller makes the result visible to its next use. Takes one
    // descriptor set from `sets`, the arena of the submission it records into.
    void record(VkCommandBuffer cmd, const gpu::Buffer& planes, VkDeviceSize offset, const YuvFrame& frame,
                YuvMatrix matrix, YuvRange range, gpu::Image& target, std::uint32_t layer,
                gpu::DescriptorArena& sets);

    // Hostless: stages, converts, waits, and leaves `target` ready for compute-shader sampling.
    void convert(const YuvFrame& frame, YuvMatrix matrix, YuvRange range, gpu::Image& target,
                 std::uint32_t layer);

private:
    gpu::Context& context_;
    gpu::ComputePipeline pipeline_;
    gpu::Buffer staging_;       // host-visible storage buffer of convert(), grown on demand
    gpu::DescriptorArena sets_; // convert()'s
};

} // namespace lf::codec
