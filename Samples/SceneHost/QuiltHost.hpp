#pragma once
// The host's frame loop for a multi-view display (HostSettings::quilt): each frame a quilt of the display
// rig's cameras (QuiltFrames.hpp), written as PNG stills named with the quilt suffix and as an MP4 of quilts,
// optionally interleaved for a lenticular calibration; per-stage timings as the plain host's.
#include "CameraPath.hpp"
#include "SceneHost.hpp"

namespace lf::host {

// `path`, `animation` and `duration` as runHost resolved them.
HostResult runQuiltHost(const HostSettings& settings, const scene::Scene& scene, const CameraPath& path,
                        int animation, float duration);

} // namespace lf::host
