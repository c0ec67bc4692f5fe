#include "Node/ViewDisparityTexture.hpp"

#include "Node/SampledArray.hpp"

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <span>
#include <vector>

namespace lf::node {

namespace {

std::vector<std::uint16_t> halves(const ImageF& map, const FocusRange& range) {
    std::vector<std::uint16_t> out;
    out.reserve(map.data.size());
    for (float d : map.data)
        out.push_back(glm::packHalf1x16(encodeViewDisparity(d, range)));
    return out;
}

gpu::Image upload(gpu::Context& context, const std::vector<ImageF>& layers, const FocusRange& range,
                  int width, int height, const std::string& name) {
    gpu::Image image =
        makeSampledArray(context, width, height, int(layers.size()), kViewDisparityFormat, name);
    uploadLayers(context, image, layers.size(), kViewDisparityTexelBytes,
                 [&](std::size_t i) { return halves(layers[i], range); });
    return image;
}

} // namespace

float encodeViewDisparity(float disparity, const FocusRange& range) {
    const float t = (disparity - range.min) / (range.max - range.min);
    return std::clamp(t, 0.0f, 1.0f) - 0.5f;
}

float decodeViewDisparity(float code, const FocusRange& range) {
    return range.min + (code + 0.5f) * (range.max - range.min);
}

gpu::Image uploadViewDisparity(gpu::Context& context, const ViewDisparityMaps& maps, const FocusRange& range,
                               const std::string& name) {
    return upload(context, maps.maps, range, maps.width, maps.height, name);
}

gpu::Image viewDisparityPlaceholder(gpu::Context& context, const std::string& name) {
    return upload(context, {ImageF(1, 1, 1, 0.0f)}, FocusRange{0.0f, 1.0f}, 1, 1, name);
}

} // namespace lf::node
