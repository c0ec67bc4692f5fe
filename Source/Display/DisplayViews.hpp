#pragma once
// Rendering a display's views from a light field: the N novel views of the display camera model
// (Display/DisplayCamera.hpp) with the per-pixel renderer (all in focus), and the quilt made of them at a
// zero-parallax disparity. The views are rendered once; refocusing the quilt is a shift of each view.
#include "Core/Grid.hpp"
#include "Core/Image.hpp"
#include "Core/Progress.hpp"
#include "Display/DisplayCamera.hpp"
#include "Display/QuiltCompose.hpp"
#include "Display/QuiltLayout.hpp"
#include "Render/Renderer.hpp"

#include <vector>

namespace lf::display {

struct DisplayViewSet {
    std::vector<DisplayView> views;
    std::vector<ImageRGBA8> images; // native size, leftmost first
    ImageF centreFocusMap;          // the focus map at the baseline's centre (the autofocus reads it)
    FocusRange range;               // the scan range the renderer used
    double rendererMs = 0.0;        // the renderer's own timings summed (GPU timestamps, CPU wall clock)
};

// Renders `viewCount` views (plus the baseline's centre when no view lies on it, for its focus map).
DisplayViewSet renderDisplayViews(Renderer& renderer, const GridMetadata& grid, int viewCount,
                                  const DisplayCameraSettings& cameras, const FocusSettings& settings,
                                  const ProgressCallback& progress = {});

// Native-px shifts of the views for a zero-parallax disparity.
std::vector<float> zeroParallaxShifts(const std::vector<DisplayView>& views, float zeroParallax);

// The quilt of the views with the zero-parallax plane at `zeroParallax`.
ImageRGBA8 quiltAt(const DisplayViewSet& set, const QuiltLayout& layout, TileFit fit, float zeroParallax);

// Eq. 4.14's ghost width in tile px per px of disparity difference, for these views in this layout.
float ghostPixelsPerDisparity(const std::vector<DisplayView>& views, const QuiltLayout& layout,
                              const GridMetadata& grid, TileFit fit);

} // namespace lf::display
