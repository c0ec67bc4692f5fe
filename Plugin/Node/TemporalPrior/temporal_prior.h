// The temporal prior's block (TemporalPrior.hpp, temporal_prior.glsl): the previous frame's rays of one
// instance seen by one camera, whose focus map the focus pass reprojects into the current frame. Include
// from GLSL or C++ after node_shared.h; the size is checked on the C++ side.
#ifndef LF_NODE_TEMPORAL_PRIOR_H
#define LF_NODE_TEMPORAL_PRIOR_H

#include "node_shared.h"

// node_focus.comp's specialisation constant for the prior's two dispatches (beside focus_params.h's): the
// narrow scan around the prior, which lists the texels it leaves (the prior missing or no longer fitting),
// then the full scan of the listed texels alone, dispatched indirectly over the list, so that the few texels
// that need the whole range run side by side instead of holding up the SIMD lanes of neighbours that do not.
#define LF_NODE_SPEC_PRIOR_PASS 5
#define LF_NODE_PRIOR_PASS_NARROW 0
#define LF_NODE_PRIOR_PASS_FALLBACK 1
// The list (a storage buffer per focus map): a VkDispatchIndirectCommand (groups x, y, z) and the count of
// texels, then one uint per texel (x | y << 16). The narrow dispatch counts a group for every
// LF_NODE_FOCUS_GROUP texels it adds.
#define LF_NODE_PRIOR_LIST_HEADER_BYTES 16
// The still camera's refresh: a tile of LF_NODE_REFRESH_TILE² focus-map texels gets the full scan when
// (tile x + LF_NODE_REFRESH_STRIDE · tile y) mod refreshPeriod is the frame's phase (the stride spreads one
// frame's tiles over the map instead of lining them up in columns).
#define LF_NODE_REFRESH_TILE 8
#define LF_NODE_REFRESH_STRIDE 3
// The live scan's turns (TemporalSettings::scanPeriod): a tile of LF_NODE_SCAN_TILE² texels (one work
// group) scans around its prior when (tile x + LF_NODE_REFRESH_STRIDE · tile y + phase) mod scanPeriod is 0.
// Off its turn a covered texel whose prior settled keeps that value, without the narrow scan, where the texel
// it came from went fewer than scanPeriod frames unscanned (its age, in the previous frame's age map): a
// point that crosses into a tile whose turn is later waits a frame longer than the period, never more. A
// texel the proxy does not cover keeps its own pixel's previous value the same way (a texel far from the
// coverage, which holds no scanned value, is written as never to be kept).
#define LF_NODE_SCAN_TILE 8
// The texels of a focus dispatch in row order, rows LF_NODE_FOCUS_ROW_STRIDE apart (invocation i: texel
// (i mod stride, i / stride), none past the width): packed for every dispatch but the prior's narrow one,
// whose rows start on a tile so that no SIMD row mixes tiles that take different turns.
#define LF_NODE_FOCUS_ROW_STRIDE(width, narrowPrior)                                                         \
    ((narrowPrior) ? ((width) + LF_NODE_SCAN_TILE - 1) / LF_NODE_SCAN_TILE * LF_NODE_SCAN_TILE : (width))

#ifdef __cplusplus
namespace lf::node::shader {
#endif

struct PriorRays {
    mat4 assetToClip;    // the previous frame's projection · view · model
    vec3 camera;         // the previous camera's position in asset space
    float tolerance;     // disparity px: the reprojection has converged when its last step is below this
    vec2 viewportOrigin; // the previous frame's viewport, target px
    vec2 viewportSize;   //
    vec2 rectOrigin;     // and the rectangle its focus map covered
    ivec2 mapSize;       // focus-map texels written over it
    float mapScale;      // target px per focus-map texel
    int steps;           // ± hypothesis steps scanned around the prior
    int iterations;      // fixed-point iterations of the reprojection
    int followSteps;     // hypotheses followed down the cost past the window's end before the full scan
    // A still camera (the rays equal the previous frame's): the tiles whose turn it is get the full scan, the
    // others scan around the previous frame's unfiltered map (docs/node.md "Temporal prior", still camera).
    int refreshPeriod; // tiles take turns over this many still frames; 0 = no refresh
    int refreshPhase;  // this frame's turn, 0..refreshPeriod - 1; -1: the camera moved (no refresh)
    int writeRaw;      // 1: also write the scan's map before the filter chain (the next frame's still prior)
                       // and its age map (the frames each texel's value went unscanned)
    int scanPeriod;    // the tiles take turns for the narrow scan over this many frames; 1: off
    int scanPhase;     // this frame's turn, 0..scanPeriod - 1
    int previousAges;  // 1: the previous frame wrote its age map (else every previous texel was scanned)
    int pad0;
    int pad1;
};
LF_NODE_STATIC_ASSERT_SIZE(PriorRays, 160)

#ifdef __cplusplus
} // namespace lf::node::shader
#endif

#endif
