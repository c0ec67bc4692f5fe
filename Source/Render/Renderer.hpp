#pragma once
// The novel-view renderer interface shared by the GPU implementation and the CPU reference.
#include "Core/Grid.hpp"
#include "Core/Image.hpp"
#include "Render/FocusSettings.hpp"

#include <cstdint>

namespace lf {

// A novel view at a continuous grid position (column, row), e.g. (3.5, 3.5) is the centre of the cell
// whose top-left view is (3, 3).
struct NovelView {
    float column = 0.0f;
    float row = 0.0f;
};

// How synthesis blends the four nearest views: the edge mode, occlusion-aware blending (sigma > 0,
// FocusSettings::blendSigma; Shaders/include/view_blend.h) and how the views are read.
struct ViewBlending {
    EdgeSampling edges = EdgeSampling::Clamp;
    float sigma = 0.0f;
    Resampling resampling = Resampling::Bilinear;
};
inline ViewBlending viewBlending(const FocusSettings& settings) {
    return {settings.edges, settings.blendSigma, settings.resampling};
}

struct Timings {
    double rangeMs = 0.0;     // automatic range (0 when not run: known range, or kept from an earlier render)
    double focusMs = 0.0;     // focus scan
    double filterMs = 0.0;    // focus-map filters
    double synthesisMs = 0.0; // shift-sum at the map's focus
    double postEffectsMs = 0.0; // depth of field (0 when off)
    double totalMs() const { return rangeMs + focusMs + filterMs + synthesisMs + postEffectsMs; }
};

struct RenderResult {
    ImageF colour;    // RGBA, native resolution
    ImageF focusMap;  // 1 channel, disparity px, native resolution / mapDivisor
    FocusRange range; // range the scan used
    Timings timings;  // GPU: timestamp queries; CPU: wall clock
    // CPU reference only (0 on the GPU): hypotheses the per-pixel scan costed over the whole map, both
    // pyramid levels included; brute force costs map texels × N.
    std::uint64_t costEvaluations = 0;
};

class Renderer {
public:
    virtual ~Renderer() = default;
    // Renders one novel view of the light field this renderer was created for.
    virtual RenderResult render(const NovelView& view, const FocusSettings& settings) = 0;
};

} // namespace lf
