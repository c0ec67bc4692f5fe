#pragma once
// The ground truth of a host frame and the masks its metrics are taken over (DESIGN §3 "Measured in place"):
// the host's opaque scene and every placement's captured scene (LF_light_field.source, clipped to its proxy,
// Scene/PlacedSource.hpp) rasterised at `supersample` times the frame's size, composited by depth and
// box-filtered: by default 8 x 8 samples a pixel, where the truth has converged (docs/scene-host.md "How many
// samples the truth needs": at 2 x 2, the views' own filter, the truth itself was 0.5-3.5 % of the box's seen
// pixels off by more than 0.1 from its 8 x 8 self, more than the 1 % the evaluation's goal allows). Per
// pixel:
//   covered  every sample's ray meets one placement's proxy before any host geometry (the pixels the light
//            field is drawn on);
//   seen     covered, and every sample's truth was seen by some grid view of that placement's capture (from
//            the capture's depth maps, Scene/CaptureVisibility.hpp): the surface itself, or, for a ray that
//            meets none of the captured content inside the proxy, the background behind a window or the
//            empty inside of a box.
#include "LightFieldPass.hpp"
#include "Scene/CaptureVisibility.hpp"
#include "Scene/PlacedSource.hpp"
#include "Scene/SceneRasteriser.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace lf::host {

struct TruthFrame {
    ImageRGBA8 colour;
    std::vector<std::uint8_t> covered; // width x height, 1 inside
    std::vector<std::uint8_t> seen;    // width x height, 1 inside (all 0 when no placement has a capture)
};

class InSceneTruth {
public:
    // Every placement of `host` must name its source (else lf::Error naming the field); `drawn` are the
    // placements as the light field pass draws them. `supersample` 0: kDefaultSupersample.
    static constexpr int kDefaultSupersample = 8;
    InSceneTruth(gpu::Context& context, const scene::Scene& host, const std::vector<DrawnPlacement>& drawn,
                 int supersample = 0);
    ~InSceneTruth();
    InSceneTruth(const InSceneTruth&) = delete;
    InSceneTruth& operator=(const InSceneTruth&) = delete;

    int supersample() const { return supersample_; }
    // Whether every placement has a capture to decide which pixels were seen.
    bool decidesSeen() const;
    // The disparity of placement i's capture distance (the fixed-focus blend's), or the middle of its
    // asset's focus range without a capture.
    float blendFocus(std::size_t placement) const;

    TruthFrame render(const scene::Camera& camera, const std::vector<glm::mat4>& world,
                      const std::vector<DrawnPlacement>& drawn, int width, int height);

private:
    struct Source {
        std::unique_ptr<scene::PlacedSource> scene;
        std::optional<scene::CaptureVisibility> visibility;
        float blendFocus = 0.0f;
    };
    int supersample_ = 1;
    std::vector<Source> sources_; // per placement
    std::unique_ptr<scene::SceneRasteriser> rasteriser_;
    std::unique_ptr<scene::RenderTarget> target_;
};

} // namespace lf::host
