#pragma once
// An animated quilt of a light field (issue 14 item 1, "for a camera path"): over `frames` frames the display
// rig moves along the grid's rows from one row to another (the rig's cameras stay on a row: a captured grid's
// baseline is all the horizontal room there is) and/or its zero-parallax plane is pulled from one disparity
// to another, both linearly with both ends included. Frame i's request is the base request with that row and
// plane; a path without a focus pull keeps the plane the first frame chose (autofocus runs once, so the plane
// does not jitter from frame to frame).
#include "Display/QuiltMaker.hpp"

#include <optional>
#include <utility>

namespace lf::display {

struct QuiltPath {
    int frames = 1;
    std::optional<std::pair<float, float>> rows;  // grid row at the first and the last frame
    std::optional<std::pair<float, float>> focus; // zero-parallax disparity at the first and the last frame
};

// Throws lf::Error naming the value: frames < 1 or > kMaxPathFrames, a row outside the grid.
void validate(const QuiltPath& path, const GridMetadata& grid);
inline constexpr int kMaxPathFrames = 100000;

// The request for frame `frame` (0-based). `chosenPlane`: the plane frame 0 used (its autofocus result),
// kept for the later frames of a path without a focus pull.
QuiltRequest frameRequest(const QuiltRequest& base, const QuiltPath& path, int frame,
                          std::optional<float> chosenPlane);

} // namespace lf::display
