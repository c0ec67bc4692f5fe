#pragma once
// The ground truth of a light field placement (DESIGN §3 "Measured in place"): its captured scene
// (LF_light_field.source) rasterised where the light field is drawn. The scene is loaded, posed as it was
// captured, cut to the proxy's volume in the asset frame (behind the window's plane, or inside the box) and
// drawn from the host camera mapped into the captured scene's own world: a placement is a similarity, so
// moving the camera instead of the scene keeps the lighting and reflections the capture rendered.
#include "Gpu/Context.hpp"
#include "Scene/Camera.hpp"
#include "Scene/SceneClipping.hpp"
#include "Scene/SceneModel.hpp"
#include "Scene/SceneRasteriser.hpp"

#include <memory>
#include <vector>

namespace lf::scene {

// Where the proxy holds the light field's content, in the asset frame: a window keeps everything behind
// its plane (z <= 0), a box the volume |x| <= halfExtent.x, |y| <= halfExtent.y, -depth <= z <= 0.
struct ProxyVolume {
    bool box = false;
    glm::vec2 halfExtent{0.0f};
    float depth = 0.0f;
};
std::vector<ClipPlane> proxyPlanes(const ProxyVolume& volume);

// One frame of a placed source, at the size it was rendered.
struct SourceFrame {
    ImageRGBA8 colour;
    std::vector<glm::vec3> assetPoints; // per pixel, the surface in the asset frame
    std::vector<float> hostDepth;       // per pixel, view depth in host units; 0 where no geometry
};

class PlacedSource {
public:
    // `animation`, `time`: the pose the capture saw (capture.json), -1 and 0 for the rest pose.
    PlacedSource(gpu::Context& context, const CapturedSource& source, const ProxyVolume& volume,
                 int animation = -1, float time = 0.0f);
    ~PlacedSource();
    PlacedSource(const PlacedSource&) = delete;
    PlacedSource& operator=(const PlacedSource&) = delete;

    // The source seen by `hostCamera` when the placement maps the asset frame into the host's world by
    // `assetToHost` (a similarity: rotation, translation, uniform scale; anything else is an lf::Error).
    SourceFrame render(const Camera& hostCamera, const glm::mat4& assetToHost, std::uint32_t width,
                       std::uint32_t height);

    const Scene& clipped() const { return clipped_; }

private:
    glm::mat4 assetToScene_;
    Scene clipped_;
    std::vector<glm::mat4> identity_;
    std::unique_ptr<SceneRasteriser> rasteriser_;
    std::unique_ptr<RenderTarget> target_;
};

// The uniform scale of a similarity transform; lf::Error naming `what` when `m` is not one.
float similarityScale(const glm::mat4& m, const std::string& what);

} // namespace lf::scene
