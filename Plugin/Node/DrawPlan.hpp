#pragma once
// What the node keeps per instance between frames, and what it works out per instance and camera before it
// records anything: the proxy's screen rectangle, the ProxyRays block of its rays, and the grid views those
// rays need now and (from the camera's motion) next frame.
#include "Node/CompositePass/CompositePass.hpp"
#include "Node/FocusPass/FocusPass.hpp"
#include "Node/NodeTypes.hpp"
#include "Node/TemporalPrior/TemporalPrior.hpp"
#include "Node/ViewSelection.hpp"
#include "node_shared.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <optional>
#include <vector>

namespace lf::node {

// One instance as seen by one camera index, kept between frames (per-camera history goes here).
struct CameraState {
    FocusMaps focusMaps;
    std::optional<glm::mat4> previousModelView; // the last frame's, to predict the next frame's views
    TemporalHistory temporal;                   // the previous frame's focus, for the temporal prior
    ColourHistory colourHistory;                // the colours it showed, where the colour history is on
};

struct InstanceState {
    InstanceDesc desc;
    std::vector<CameraState> cameras; // by camera index of the executes that drew it
    CameraState& camera(std::size_t index);
    std::uint64_t focusMapBytes() const;
    std::uint64_t colourHistoryBytes() const;
};

// One instance seen by one camera: everything its passes need, resolved before recording.
struct DrawItem {
    InstanceState* instance = nullptr;
    std::size_t camera = 0;
    glm::mat4 modelView{1.0f};
    float hostFocal = 0.0f; // the camera's horizontal focal length, target px
    ScreenRect rect;
    shader::ProxyRays rays{};
    std::vector<int> views;     // grid views its rays need this frame
    std::vector<int> nextViews; // and the next frame's not among them (to decode ahead)
    bool filtered = false;      // the filter pass runs over its map
    int resultIndex = 0;        // the focus map holding the result (after the filter chain)
    FocusItem focus;
    CompositeItem composite;
};

// The depth behind the plane of an instance's box: its own, or the far end of the asset's focus range.
float boxDepthOf(const InstanceDesc& desc);
// The instance's window quad or box.
ProxyShape shapeOf(const InstanceDesc& desc);

// The instance seen through `view` (camera index `camera`): its rectangle, rays and views; nothing when the
// proxy covers no pixel of the viewport.
// `blockRadius`: the focus scan's block radius in view px (blockRadiusFor).
std::optional<DrawItem> planDraw(InstanceState& instance, std::size_t camera, const ViewTarget& view,
                                 float blockRadius);

// How far the instance's rays reach (ViewSelection.hpp), seen by a camera of focal length `hostFocal`
// (target px) with the scan's block radius `blockRadius` (view px).
RayReach rayReach(const InstanceDesc& desc, float hostFocal, float blockRadius);

// The viewport of a camera's targets (its whole extent when the viewport's size is zero).
ScreenRect viewportOf(const ViewTarget& view);

} // namespace lf::node
