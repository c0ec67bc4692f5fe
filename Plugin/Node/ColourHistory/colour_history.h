// The colour history's block (ColourHistory.hpp, colour_history.glsl): what the composite pass needs to blend
// one instance's reprojected colour of the previous frame into this frame's, seen by one camera. Include from
// GLSL or C++ after node_shared.h; the size is checked on the C++ side.
#ifndef LF_NODE_COLOUR_HISTORY_H
#define LF_NODE_COLOUR_HISTORY_H

#include "node_shared.h"

// The history images (RGBA16F, the viewport's size): rgb the colour the composite showed, a the view depth
// (clip w) of the point it showed; a texel no fragment wrote holds 0 (cleared), which no point in front of
// the camera has.
#define LF_NODE_HISTORY_FORMAT_GLSL rgba16f

#ifdef __cplusplus
namespace lf::node::shader {
#endif

struct HistoryParams {
    mat4 previousAssetToClip;    // the previous frame's projection · view · model
    vec2 previousViewportOrigin; // the previous frame's viewport, target px (its history covers it)
    vec2 previousViewportSize;   //
    vec2 viewportOrigin;         // this frame's: history texel = pixel − viewportOrigin
    float currentWeight;         // the current frame's share of the blend (1: the history is not used)
    float depthTolerance;        // a history texel whose view depth differs by more (relative) shows another
                                 // surface (a disocclusion) and is not used
    float clampMargin;           // the views' colour box the history is clamped to is widened by this
    int valid; // 0: no history this frame (first frame, camera cut): the current colour alone
    int pad0;
    int pad1;
};
LF_NODE_STATIC_ASSERT_SIZE(HistoryParams, 112)

#ifdef __cplusplus
} // namespace lf::node::shader
#endif

#endif
