#pragma once
// The optimal camera grid of thesis §3.7 (Eq. 3.9-3.18, derivation in docs/capture.md): the spacing of a
// planar camera grid that gives the same view overlap o in both axes at the distance d of the scene,
//     tan(fv/2) = tan(fh/2) * lv / lh                    (3.9)
//     sh = 2 tan(fh/2) d - o,   sv = 2 tan(fv/2) d - o   (3.16, 3.17, with o_h = o_v = o: 3.18)
// and the screen-space estimate of d from a render that stores world positions as colours.
#include "Core/Image.hpp"
#include "Scene/Camera.hpp"

namespace lf::scene {

struct GridSpacing {
    double horizontal = 0.0;  // s_h, metres between columns
    double vertical = 0.0;    // s_v, metres between rows
    double verticalFov = 0.0; // f_v, radians (Eq. 3.9)
    double overlapStartH =
        0.0; // d_1 of Eq. 3.14 for the columns: where neighbouring frustums start to overlap
    double overlapStartV = 0.0; // the same for the rows
};

// Eq. 3.9-3.18 for a view of lh x lv pixels with horizontal field of view `horizontalFov` (radians), the
// scene at `distance` and an overlap of `overlap` metres (the width of the strip both neighbours see at
// that distance, equal in both axes). Throws lf::Error when a spacing would not be positive (the overlap
// is at least the frustum's extent at that distance).
GridSpacing optimalGridSpacing(double horizontalFov, int width, int height, double distance, double overlap);

// The overlap in metres for a fraction of the smaller frustum extent at `distance` (the thesis defines the
// minimal overlap on the shorter axis, §3.7.1): fraction 0.9 = neighbours share 90 % of the short side.
double overlapFromFraction(double fraction, double horizontalFov, int width, int height, double distance);

// The distance from the camera plane of `camera` to the average visible geometry: the mean world position
// of every pixel of `positions` (RGBA32F, xyz world, w view depth > 0 where geometry was drawn), measured
// along the camera's viewing axis. Throws lf::Error when no pixel saw geometry.
double estimateSceneDistance(const ImageF& positions, const Camera& camera);

} // namespace lf::scene
