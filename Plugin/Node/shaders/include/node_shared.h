// Structs and constants shared by the node's GLSL passes and Plugin/Node (C++). Include from GLSL (after
// #version) or from C++; sizes are checked with static_assert on the C++ side.
//
// Every member sits at the offset std140 / std430 give it without padding (vec3 + float and vec2 pairs
// start on 16 bytes), so the same declaration is the C++ struct and the GLSL block.
#ifndef LF_NODE_SHARED_H
#define LF_NODE_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace lf::node::shader {
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using ivec2 = glm::ivec2;
using mat4 = glm::mat4;
#define LF_NODE_STATIC_ASSERT_SIZE(type, size)                                                               \
    static_assert(sizeof(type) == (size), #type " layout drifted from GLSL");
#else
#define LF_NODE_STATIC_ASSERT_SIZE(type, size)
#endif

// The focus pass' work groups (node_focus.comp): LF_NODE_FOCUS_GROUP invocations in one dimension, one a
// texel of the map in row order (LF_NODE_FOCUS_ROW_STRIDE). Packed so, a small map's texels fill whole SIMD
// rows, and its few groups still spread over the cores: 8 x 8 groups left partial rows at every row's end and
// put a 16 x 16 px proxy's whole coarse map (8 x 8) on one core (docs/benchmarks.md, "Issue 11, session 11").
#define LF_NODE_FOCUS_GROUP 32

// The views' level-of-detail chain (ViewLevels/ViewLevels.hpp): the view array's mip levels, at most this
// many (level 0 the views, each further level half the size of the one above).
#define LF_NODE_VIEW_LEVELS 5

// ProxyRays::proxy
#define LF_NODE_PROXY_WINDOW 0
#define LF_NODE_PROXY_BOX 1

// One proxy instance seen by one camera: the rays through the host's pixels and what they meet (the proxy,
// the grid, its views and the focus range). Binding 1 (std140 uniform) of the focus pass and the composite
// pass, read by node_ray.glsl as `rays`. Asset space: DESIGN §3 (view (c, r) at ((c − (S−1)/2)·Δx,
// −(r − (T−1)/2)·Δy, 0), looking along −Z).
struct ProxyRays {
    mat4 clipToAsset;     // inverse(projection · view · model): host clip space -> asset space
    mat4 assetToClip;     // projection · view · model
    vec3 camera;          // the camera's position in asset space
    float boxDepth;       // m behind the plane (box proxy)
    vec2 viewportOrigin;  // the host viewport, target px
    vec2 viewportSize;    //
    vec2 rectOrigin;      // the proxy's screen rectangle (the focus map's area), target px
    vec2 gridSize;        // S, T
    vec2 viewSize;        // W, H (px)
    vec2 spacing;         // Δx, Δy (m)
    float focalLength;    // fx = fy (px)
    float d0;             // zero-disparity offset (px)
    float rangeMin;       // the asset's focus range (disparity px)
    float rangeMax;       //
    float rowRatio;       // ρ
    float mapScale;       // target px per focus-map texel
    float marginCells;    // the window quad / box extends this many cells beyond the outer views
    float fadeCells;      // fade to transparent over this many cells outside the grid; 0 = clamp
    float viewFadePixels; // fade a view's weight over this many px outside its image; 0 = clamp
    int proxy;            // LF_NODE_PROXY_*
    ivec2 mapSize;        // focus-map texels in use (over the rectangle)
    int viewLevels;       // levels of the views sampled by footprint: 1 = level 0 only (no chain)
    float levelBias;      // added to every sample's level (NodeSettings::levelBias; 0 without the chain)
    int pad2;
    int pad3;
};
LF_NODE_STATIC_ASSERT_SIZE(ProxyRays, 256)

#ifdef __cplusplus
} // namespace lf::node::shader
#endif

#endif
