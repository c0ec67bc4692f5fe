#pragma once
// Procedural light fields with exact ground truth, for tests and bundled content.
//
// A scene is a stack of fronto-parallel layers, each with a constant disparity d (px per column step)
// and a band-limited procedural texture defined in the pixel coordinates of the centre view
// (c0, r0) = ((S-1)/2, (T-1)/2). Per DESIGN §2 a point seen at p in the view at (c0, r0) is at
// p − d·((c − c0), ρ·(r − r0)) in view (c, r); so pixel q of view (c, r) shows the layer point at
// p = q + d·((c − c0), ρ·(r − r0)). Each pixel centre (x + 0.5, y + 0.5) is evaluated analytically
// (no resampling); the nearest covering layer (largest d; the earlier one on ties) wins.
#include "Core/Grid.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace lf {

// One sinusoid of a texture: amplitude per RGB channel of sin(2π(fx·x + fy·y) + phase).
struct TextureWave {
    double frequencyX = 0.0; // cycles per px
    double frequencyY = 0.0;
    double phase = 0.0; // radians
    std::array<float, 3> amplitude{};
};

struct SyntheticTexture {
    std::array<float, 3> base{0.5f, 0.5f, 0.5f};
    std::vector<TextureWave> waves;

    // RGB at a point of the centre view's pixel coordinates.
    std::array<float, 3> colourAt(double x, double y) const;
};

// A seeded random texture: `waveCount` sinusoids with periods in [minPeriod, maxPeriod] px (≥ 4 px
// keeps it band-limited, so point sampling does not alias), random directions and phases, a base
// colour in [0.35, 0.65] and at most ±0.3 of variation per channel (never clipped). The generator is
// our own, so a seed gives the same texture on every platform.
SyntheticTexture randomTexture(std::uint64_t seed, int waveCount = 4, double minPeriod = 4.0,
                               double maxPeriod = 24.0);

// A rectangle in the centre view's pixel coordinates, half-open: [x0, x1) x [y0, y1).
struct LayerRect {
    double x0 = 0.0;
    double y0 = 0.0;
    double x1 = 0.0;
    double y1 = 0.0;
};

struct SyntheticLayer {
    float disparity = 0.0f;        // px per column step; larger is nearer
    std::optional<LayerRect> rect; // empty: the layer is infinite
    SyntheticTexture texture;
};

struct SyntheticScene {
    std::vector<SyntheticLayer> layers;
};

// One infinite textured plane at `disparity`.
SyntheticScene planeScene(float disparity, std::uint64_t seed = 1);
// A background plane (d = −1) and two overlapping foreground rectangles (d = 0.5 and d = 1.5), sized
// for a width x height view.
SyntheticScene layeredScene(int width = 64, int height = 64, std::uint64_t seed = 7);

// Every view of the grid (columns, rows, width, height and spacing used; ρ = spacingY / spacingX),
// quantised to RGBA8. The returned grid is `grid`, with the layers' disparity span as focus range
// when `grid` has none (± 1 px around a single plane, so the range is never empty).
LightField makeSyntheticLightField(const SyntheticScene& scene, GridMetadata grid);

// The exact RGBA (alpha 1) view at a continuous grid position; pixels no layer covers are black.
ImageF renderSyntheticView(const SyntheticScene& scene, const GridMetadata& grid, float column, float row);

// The true disparity of every pixel of that view (1 channel); NaN where no layer covers it.
ImageF syntheticDisparity(const SyntheticScene& scene, const GridMetadata& grid, float column, float row);

} // namespace lf
