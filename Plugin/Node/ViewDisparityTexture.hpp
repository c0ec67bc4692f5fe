#pragma once
// The GPU copy of each grid view's own disparity (AssetSource::viewDisparityMaps), one layer per view (index
// r·S + c), resident for every view: its format, the conversion at upload and its bytes, in one place.
// R16F (docs/node.md "Per-view disparity", docs/benchmarks.md "Issue 11", session 9): half the bytes of R32F
// and the shaders still read floats; on the box orbit at 128² it draws the same frames as R32F.
#include "Core/ViewDisparity.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"

#include <cstdint>
#include <string>

namespace lf::node {

inline constexpr VkFormat kViewDisparityFormat = VK_FORMAT_R16_SFLOAT;
inline constexpr std::uint64_t kViewDisparityTexelBytes = 2;

// The maps as a sampled array (validated by the caller: validateViewDisparityMaps), uploaded with one
// hostless submission and left in SHADER_READ_ONLY_OPTIMAL layout.
gpu::Image uploadViewDisparity(gpu::Context& context, const ViewDisparityMaps& maps, const std::string& name);
// The 1-texel placeholder bound where an asset has none (or the node does not use it): the descriptor
// set's binding must hold some image.
gpu::Image viewDisparityPlaceholder(gpu::Context& context, const std::string& name);

// Device bytes of such an image.
inline std::uint64_t viewDisparityBytes(const gpu::Image& image) {
    return std::uint64_t(image.width()) * image.height() * image.layers() * kViewDisparityTexelBytes;
}

} // namespace lf::node
