#pragma once
// The GPU copy of each grid view's own disparity (AssetSource::viewDisparityMaps), one layer per view (index
// r·S + c), resident for every view: its format, the conversion at upload and its bytes, in one place.
// R16F (docs/node.md "Per-view disparity", docs/benchmarks.md "Issue 11", session 9): half the bytes of R32F,
// and a format every Vulkan device samples (16-bit UNORM is optional). It holds the disparity's place in the
// asset's focus range, shifted to [-0.5, 0.5], not the disparity: a half float keeps 2^-12 of that, so the
// error is at most range / 4096 (1.6 % of the node's tolerance of half a step of 32) whatever the range,
// where raw disparity would keep |d| * 2^-11, a large part of the tolerance for a narrow range far from 0.
// The shaders clamp into that range anyway (the far end stands for "no geometry"), so nothing is lost by it.
#include "Core/Grid.hpp"
#include "Core/ViewDisparity.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"

#include <cstdint>
#include <string>

namespace lf::node {

inline constexpr VkFormat kViewDisparityFormat = VK_FORMAT_R16_SFLOAT;
inline constexpr std::uint64_t kViewDisparityTexelBytes = 2;

// The code a disparity is stored as, and back (view_disparity.glsl's ownDisparity mirrors the decode).
float encodeViewDisparity(float disparity, const FocusRange& range);
float decodeViewDisparity(float code, const FocusRange& range);

// The maps as a sampled array (validated by the caller: validateViewDisparityMaps), uploaded with one
// hostless submission and left in SHADER_READ_ONLY_OPTIMAL layout. `range` is the asset's focus range
// (NodeAsset::range, the shaders' rays.rangeMin / rangeMax).
gpu::Image uploadViewDisparity(gpu::Context& context, const ViewDisparityMaps& maps, const FocusRange& range,
                               const std::string& name);
// The 1-texel placeholder bound where an asset has none (or the node does not use it): the descriptor
// set's binding must hold some image.
gpu::Image viewDisparityPlaceholder(gpu::Context& context, const std::string& name);

// Device bytes of such an image.
inline std::uint64_t viewDisparityBytes(const gpu::Image& image) {
    return std::uint64_t(image.width()) * image.height() * image.layers() * kViewDisparityTexelBytes;
}

} // namespace lf::node
