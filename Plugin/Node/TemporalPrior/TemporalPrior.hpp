#pragma once
// The temporal prior of the live and hybrid focus modes (issue 12 item 2; docs/node.md "Temporal prior").
// Each instance keeps, per camera, the focus maps the previous frame wrote and that frame's rays; the focus
// pass reprojects that map into the current frame (temporal_prior.glsl) and scans a few hypotheses around it
// instead of the whole range; the texels where the prior is missing or no longer fits are listed and scanned
// in full by a second, indirect dispatch over the list (node_focus.comp, temporal_prior.h). A camera cut — a
// host flag, or a move or turn beyond the settings' thresholds — drops the history, so the frame is exactly a
// fresh node's.
#include "Core/Grid.hpp"
#include "Node/FocusPass/FocusPass.hpp"
#include "Node/NodeTypes.hpp"
#include "node_shared.h"
#include "temporal_prior.h"

#include <glm/glm.hpp>

namespace lf::node {

// What one instance seen by one camera keeps of the previous frame.
struct TemporalHistory {
    FocusMaps previous;       // the maps the previous frame wrote; its result is previous.maps[resultIndex]
    int resultIndex = 0;      // after the filter chain
    shader::ProxyRays rays{}; // the previous frame's rays
    bool valid = false;       // false: no previous frame, or dropped by a cut
    bool rawWritten = false; // the previous frame's scan also wrote previous.raw (a live scan with the prior)
    int stillFrames = 0;     // consecutive frames whose rays equalled the one before (the refresh's turns)
    int frames = 0;          // frames kept since the last drop (the scan turns' phase)
    void drop() {
        valid = false;
        stillFrames = 0;
        frames = 0;
    }
};

// Whether two frames' rays are the same (the camera and the instance did not move, nor the viewport or the
// rectangle): a still camera, whose prior is refreshed tile by tile with the full scan.
bool sameRays(const shader::ProxyRays& a, const shader::ProxyRays& b);

// Whether the camera moved (in the asset's space: camera or instance motion) between two frames by more
// than the settings allow: the distance moved beyond cutDistance times the camera's distance from the
// grid's centre (the grid's width at least), or a turn of the view direction beyond cutAngle.
bool isCameraCut(const TemporalSettings& settings, const glm::mat4& previousModelView,
                 const glm::mat4& modelView, const GridMetadata& grid);

// The prior's block for this frame, from the history. `still`: the rays equal the history's (sameRays) and
// the previous frame wrote its unfiltered map: this frame's refresh phase is set. `writeRaw`: the scan writes
// its unfiltered and age maps (a live scan).
shader::PriorRays priorRays(const TemporalHistory& history, const TemporalSettings& settings,
                            float hypothesisStep, bool still, bool writeRaw);

// After the frame is recorded: the maps it wrote become the history and the history's maps are written
// next (double buffering, so the pass never reads the map it writes). `rawWritten`: the frame's scan wrote
// written.raw.
void commitHistory(FocusMaps& written, TemporalHistory& history, const shader::ProxyRays& rays,
                   int resultIndex, bool rawWritten);

} // namespace lf::node
