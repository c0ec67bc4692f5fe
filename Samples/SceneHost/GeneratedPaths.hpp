#pragma once
// Camera paths generated along a light field placement (issue 11), in its asset frame (DESIGN §3: the grid's
// camera plane z = 0, the captured scene towards -Z, the viewer towards +Z) and sized by the grid's width,
// then mapped into the host's world by the placement. One key per frame at `fps`, so a path written as JSON
// replays exactly:
//   dolly  the camera on the window's axis from 0.2x to 10x the grid width in front of it, looking at its
//          centre, the distance growing geometrically (the same number of frames per doubling);
//   sweep  at `distance` grid widths from the window's centre, looking at it, the viewing direction turning
//          0 -> -30 -> +30 -> 0 degrees of yaw (about +Y), then 0 -> -15 -> +15 -> 0 degrees of pitch;
//   orbit  at `distance` grid widths from the box's front-face centre, looking at it, -60 -> +60 degrees of
//          yaw around it;
//   away   the proxy out of sight (issue 11 must-show 4: what an instance with no covered pixel costs): 2x
//          the grid width in front of it looking away (behind the camera), then looking sideways (90 degrees
//          off the view axis), then 2x behind its plane looking at its back (a
//          window's back; a box's content would be in sight there).
#include "CameraPath.hpp"

#include <string>

namespace lf::host {

struct GeneratedPathSettings {
    float duration = 4.0f;     // seconds of camera motion
    float fps = 24.0f;         // frames per second of camera motion
    float yfovDegrees = 40.0f; // the camera's vertical field of view
    float distance = 0.0f;     // grid widths from the proxy (sweep, orbit); 0: the path's own default
};

// The placement: asset frame -> host world (a similarity) and the grid's width in asset units.
struct PathAnchor {
    glm::mat4 assetToWorld{1.0f};
    float gridWidth = 1.0f;
};

inline constexpr const char* kGeneratedPathNames = "dolly, sweep, orbit, away";
bool isGeneratedPath(const std::string& name);
// Keys of the named path; lf::Error for an unknown name or settings out of range.
PathKeys generatePath(const std::string& name, const PathAnchor& anchor,
                      const GeneratedPathSettings& settings);

} // namespace lf::host
