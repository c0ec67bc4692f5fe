#pragma once
// The display camera model of DESIGN §7 in the project's terms: the N views of a multi-view display are
// novel views along one row of the grid, all looking the same way (no toe-in), view 0 the leftmost. View i
// sits at the angle a_i = (i/(N−1) − ½)·cone from the zero-parallax plane, so its offset along the row is
// proportional to tan(a_i); the row's usable width is the grid's (a captured grid's baseline is far narrower
// than a display's cone at any practical distance), so the offsets are scaled to put the outermost views at
// ±baseline·(S−1)/2 columns from the centre: "across the grid, scaled to the cone".
//
// The sheared (off-axis) frusta that make the zero-parallax plane's window common to all views are, for
// parallel cameras, a horizontal shift of each view: a point of disparity d seen at p from the baseline's
// centre is at p − d·o_i in view i (o_i its column offset), so shifting view i by +f·o_i px keeps every
// point of disparity f still. That is thesis Eq. 4.2's refocusing, shift_i ∝ focus·(1 − 2i/N).
#include "Core/Grid.hpp"
#include "Render/Renderer.hpp"

#include <optional>
#include <vector>

namespace lf::display {

struct DisplayCameraSettings {
    double viewConeDegrees = 40.0; // the display's view cone (sets the tan spacing of the views)
    float baseline = 1.0f;         // fraction of the grid's width the views span, (0, 1]
    std::optional<float> row;      // grid row of the views; default the centre row (T−1)/2
};

struct DisplayView {
    NovelView at;              // grid position the view is rendered at
    float columnOffset = 0.0f; // o_i = at.column − the baseline's centre column
};

// Throws lf::Error naming the field when a setting is out of range for `grid`.
void validate(const DisplayCameraSettings& settings, const GridMetadata& grid);

// The N views, leftmost first.
std::vector<DisplayView> displayViews(const GridMetadata& grid, int viewCount,
                                      const DisplayCameraSettings& settings);

// The shift, in native px, that makes points of disparity `zeroParallax` show no parallax: view i is
// sampled at p − shift_i (a positive shift moves its content right).
inline float zeroParallaxShift(const DisplayView& view, float zeroParallax) {
    return zeroParallax * view.columnOffset;
}

// The mean column step between neighbouring views (the Δc of thesis Eq. 4.14 in grid columns).
float meanViewSpacing(const std::vector<DisplayView>& views);

// The cone the baseline spans seen from the zero-parallax plane, degrees: 2·atan(half-width / z_f) with
// z_f = Δx·fx/(f + d0). nullopt when the grid has no field of view or the plane is not in front (z_f ≤ 0).
std::optional<double> baselineConeDegrees(const GridMetadata& grid, const std::vector<DisplayView>& views,
                                          float zeroParallax);

} // namespace lf::display
