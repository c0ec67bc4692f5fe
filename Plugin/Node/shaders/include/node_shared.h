// Structs and constants shared by the node's GLSL passes and Plugin/Node (C++). Include from GLSL (after
// #version) or from C++; sizes are checked with static_assert on the C++ side.
#ifndef LF_NODE_SHARED_H
#define LF_NODE_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace lf::node::shader {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
#define LF_NODE_STATIC_ASSERT_SIZE(type, size)                                                               \
    static_assert(sizeof(type) == (size), #type " layout drifted from GLSL");
#else
#define LF_NODE_STATIC_ASSERT_SIZE(type, size)
#endif

#define LF_NODE_GROUP 8

// NodeFrame::mode.x
#define LF_NODE_PROXY_WINDOW 0
#define LF_NODE_PROXY_BOX 1
// NodeFrame::mode.y
#define LF_NODE_FOCUS_LIVE 0
#define LF_NODE_FOCUS_PRECOMPUTED 1
#define LF_NODE_FOCUS_HYBRID 2
// NodeFrame::mode.z
#define LF_NODE_FLAG_SADDLE 1
#define LF_NODE_FLAG_BORDER 2
#define LF_NODE_FLAG_FIXED 4 // FocusMethod::Blend: every texel at the fixed focus (distance.w)

// node_focus.comp's specialisation constants beyond lf_shared.h's LF_SPEC_SCAN / METRIC / EDGES
#define LF_NODE_SPEC_YUV 3 // convert samples to YUV before the colour distance

// Everything the focus pass and the composite pass know about one proxy instance seen by one camera
// (std140 uniform block; every member is 16-byte aligned, so C++ and GLSL agree without padding rules).
// Asset space: DESIGN §3 (view (c, r) at ((c − (S−1)/2)·Δx, −(r − (T−1)/2)·Δy, 0), looking along −Z).
struct NodeFrame {
    mat4 clipToAsset; // inverse(projection · view · model): host clip space -> asset space
    mat4 assetToClip; // projection · view · model
    vec4 camera;      // xyz: the camera's position in asset space
    vec4 viewport;    // x, y, width, height of the host viewport, target px
    vec4 rect;        // x, y, width, height of the proxy's screen rectangle (the focus map's area), target px
    vec4 grid;        // S, T, W, H
    vec4 spacing;     // Δx, Δy, fx (= fy, px), d0 (px)
    vec4 range;       // focus range min, max (disparity px), ρ, box depth (m behind the plane)
    vec4 edge;        // quad margin (cells), edge fade (cells; 0 = clamp), view fade (px; 0 = clamp),
                      // map scale (target px per focus-map texel)
    vec4 scan;        // block radius (target px), saddle sensitivity, border threshold, border tolerance
    vec4 distance;    // xyz: colour distance weights (max over channels of w_c |delta_c|); w: fixed focus
    ivec4 counts;     // hypotheses, taps, hybrid half-width (hypothesis steps), fixed-point iterations
    ivec4 mode;       // proxy, focus mode, flags, border check count
    ivec4 map;        // focus-map width, height; cell-map width, height (texels)
    ivec4 scanSteps;  // early-termination steps, gradient starts, pyramid refine steps, edges (LF_EDGE_*)
};
LF_NODE_STATIC_ASSERT_SIZE(NodeFrame, 336)

#ifdef __cplusplus
} // namespace lf::node::shader
#endif

#endif
