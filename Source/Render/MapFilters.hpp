#pragma once
// CPU reference of the focus-map filters (docs/method.md, "Focus-map filters"). Each takes a one-channel
// map and returns a filtered copy of the same size; borders are clamped (edge texels repeat). The GPU
// versions are Shaders/median3x3.comp, kuwahara.comp and snn.comp.
#include "Core/Image.hpp"
#include "Render/FocusSettings.hpp"

#include <span>

namespace lf {

// 3 x 3 median.
ImageF medianFilter3x3(const ImageF& map);
// Kuwahara, window 5 x 5 (radius 2): the four 3 x 3 quadrants that share the centre texel; the mean of
// the quadrant with the lowest variance (the first of top-left, top-right, bottom-left, bottom-right on
// a tie).
ImageF kuwaharaFilter(const ImageF& map);
// Symmetric nearest neighbour, window 3 x 3 (radius 1): of each of the four pairs of texels opposite
// each other across the centre, the one closer in value to the centre (the first of the pair on a tie);
// the mean of those four.
ImageF symmetricNearestNeighbourFilter(const ImageF& map);

// Colour-guided weighted median, window 5 x 5 (Shaders/include/weighted_median.h): `guide` holds, at the
// map's size, the views' consensus colour at each texel's scanned focus (channels 0..2).
ImageF weightedMedianFilter(const ImageF& map, const ImageF& guide, float sigma);
// The image rounded to 16-bit floats, as the GPU stores the guide (RGBA16F), so both filter the same colours.
ImageF halfPrecision(ImageF image);

// What guides the guided filters: the scan's colours and FocusSettings::guideSigma.
struct MapGuide {
    const ImageF* colours = nullptr;
    float sigma = 0.05f;
};

ImageF applyMapFilter(const ImageF& map, MapFilter filter, const MapGuide& guide = {});
// The chain, in order; an empty chain returns the map unchanged. Throws lf::Error for a guided filter
// without a guide.
ImageF applyMapFilters(ImageF map, std::span<const MapFilter> filters, const MapGuide& guide = {});

} // namespace lf
