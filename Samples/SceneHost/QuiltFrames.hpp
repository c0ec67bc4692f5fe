#pragma once
// The host's frames for a multi-view display (issue 14 item 4, docs/scene-host.md "Quilts"): the host
// camera becomes the display rig's N cameras (Display/DisplayRig.hpp: on its horizontal axis, frusta sheared
// so the zero-parallax plane's window is common); each camera's opaque scene is rasterised into a tile-sized
// target and copied into its tile of a quilt-sized target, then the light field pass draws every camera in
// ONE node execute, each camera a viewport (tile) of the quilt, sharing the assets' views. With `check`
// every camera is also drawn alone (a second node, a tile-sized target) and its tile is compared with that.
#include "Core/Image.hpp"
#include "Display/QuiltLayout.hpp"
#include "Gpu/Context.hpp"
#include "Gpu/Image.hpp"
#include "Gpu/TimestampQueries.hpp"
#include "LightFieldPass.hpp"
#include "Scene/SceneRasteriser.hpp"

#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace lf::host {

struct QuiltOptions {
    display::QuiltLayout layout;
    double viewConeDegrees = 40.0;
    // The zero-parallax plane's distance from the camera, metres; default: the nearest light field's.
    std::optional<float> focusDistance;
    bool check = false;
};

struct QuiltFrameStats {
    double opaqueMs = 0.0;     // GPU: every tile's rasterisation and copy
    double lightFieldMs = 0.0; // GPU: the one execute that draws all N cameras
    double aloneMs = 0.0; // GPU, with check: one execute of the centre camera alone (a single-view frame)
    float focusDistance = 0.0f;                               // the zero-parallax plane used, metres
    double minPsnr = std::numeric_limits<double>::infinity(); // with check: the worst tile vs alone (RGB)
    int worstTile = -1;
};

class QuiltFrames {
public:
    // `quiltPass` draws into the quilt; `alonePass` (needed with options.check) into the tile target.
    QuiltFrames(gpu::Context& context, scene::SceneRasteriser& rasteriser, const scene::Scene& scene,
                LightFieldPass* quiltPass, LightFieldPass* alonePass, const QuiltOptions& options);
    ~QuiltFrames();

    // One frame as a quilt image (tile 0 bottom-left = the leftmost camera).
    ImageRGBA8 render(const scene::Camera& camera, const std::vector<glm::mat4>& world,
                      const scene::Lighting& lighting, QuiltFrameStats& stats);

    const display::QuiltLayout& layout() const { return options_.layout; }
    // The quilt's colour (RGBA8) and depth (D32) targets, bytes (the tile-sized opaque target aside).
    std::uint64_t targetBytes() const {
        return std::uint64_t(options_.layout.width) * std::uint64_t(options_.layout.height) * (4 + 4);
    }

private:
    // The rig's cameras for the host camera at this frame.
    std::vector<scene::Camera> rigCameras(const scene::Camera& camera, const std::vector<glm::mat4>& world,
                                          float& focusDistance) const;
    void clearQuilt(VkCommandBuffer cmd);
    void copyTile(VkCommandBuffer cmd, int index);
    FrameInfo nextFrame() const;
    double singleViewMs(const scene::Camera& camera, const std::vector<glm::mat4>& world,
                        const scene::Lighting& lighting);

    gpu::Context& context_;
    scene::SceneRasteriser& rasteriser_;
    const scene::Scene& scene_;
    LightFieldPass* quiltPass_;
    LightFieldPass* alonePass_;
    QuiltOptions options_;
    std::unique_ptr<scene::RenderTarget> tile_;
    gpu::Image colour_; // the quilt: kColourFormat
    gpu::Image depth_;  // kDepthFormat, the tiles' depth for the node's depth test
    gpu::TimestampQueries timestamps_;
};

} // namespace lf::host
