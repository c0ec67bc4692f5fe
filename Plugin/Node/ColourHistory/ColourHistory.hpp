#pragma once
// The colour history of one instance seen by one camera (issue 12; docs/node.md "Colour history"): a
// reprojected history of the colour it showed, blended into the composite's colour TAA-style
// (colour_history.glsl, in the composite's history variants), so that the view blend's own error does not
// shimmer as the camera moves. Two RGBA16F images of the camera's viewport: the composite reads the one the
// previous frame wrote and writes the other; after the frame is recorded they swap. A camera cut — the host's
// flag, or a move or turn beyond NodeSettings::temporal's thresholds (isCameraCut) — or a frame the instance
// was not drawn in drops it, so the frame is exactly what the composite draws without it.
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Node/NodeTypes.hpp"
#include "colour_history.h"
#include "node_shared.h"

#include <cstdint>

namespace lf::node {

class ColourHistory {
public:
    // Images of the viewport's size (made, or remade when it changed: the history is then dropped); the
    // replaced ones go to `retired`.
    void ensure(const gpu::Context& context, int width, int height, ColourHistory& retired);
    // Whether the previous frame's colour can be blended in this frame: it was drawn in the execute just
    // before
    // (`previousExecute`) and none of the cut conditions (the caller's) holds.
    void drop() { valid_ = false; }
    bool usable(std::uint64_t previousExecute) const { return valid_ && frame_ == previousExecute; }
    shader::HistoryParams params(const TemporalSettings& settings, const shader::ProxyRays& rays,
                                 bool blend) const;
    gpu::Image& previous() { return images_[1 - current_]; }
    gpu::Image& current() { return images_[current_]; }
    // Before the composite render pass: the previous image readable by the fragment stage, the current one
    // cleared (no point shown) and writable by it.
    void prepare(VkCommandBuffer cmd);
    // After the frame `frame` is recorded: what it wrote is the next frame's history.
    void advance(std::uint64_t frame, const shader::ProxyRays& rays);
    bool made() const { return images_[0].valid(); }
    std::uint64_t bytes() const;

private:
    gpu::Image images_[2];
    int current_ = 0;
    shader::ProxyRays rays_{}; // the rays of the frame that wrote previous()
    std::uint64_t frame_ = 0;  // that frame
    bool valid_ = false;
};

} // namespace lf::node
