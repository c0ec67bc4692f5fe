// The focus pass' parameter block (FocusPass.cpp, node_focus.comp): how the texels of one proxy instance's
// focus map are chosen. The rays themselves are the ProxyRays block (node_shared.h). Include from GLSL or
// C++ as node_shared.h; the size is checked on the C++ side.
#ifndef LF_NODE_FOCUS_PARAMS_H
#define LF_NODE_FOCUS_PARAMS_H

#include "node_shared.h"

#ifdef __cplusplus
namespace lf::node::shader {
#endif

// FocusParams::focusMode
#define LF_NODE_FOCUS_LIVE 0
#define LF_NODE_FOCUS_PRECOMPUTED 1
#define LF_NODE_FOCUS_HYBRID 2
// FocusParams::flags
#define LF_NODE_FLAG_SADDLE 1
#define LF_NODE_FLAG_BORDER 2
#define LF_NODE_FLAG_FIXED 4    // FocusMethod::Blend: every texel at the fixed focus
#define LF_NODE_FLAG_SUB_STEP 8 // sub-step refinement of the live scan's choice (FocusSettings::subStep)
#define LF_NODE_FLAG_GUIDE 16   // also write the consensus colour (the weighted median's guide)
#define LF_NODE_FLAG_LEVEL_SPACING 32 // with the views' levels: hypotheses spaced by the level (levelSpacing)

// node_focus.comp's specialisation constants beyond lf_shared.h's LF_SPEC_SCAN / METRIC / EDGES
#define LF_NODE_SPEC_YUV 3 // convert samples to YUV before the colour distance (4: LF_SPEC_OCCLUSION)

struct FocusParams {
    vec3 distanceWeights;      // the colour distance: max over channels of w_c·|Δ_c|
    float fixedFocus;          // LF_NODE_FLAG_FIXED: disparity px
    float blockRadius;         // block taps' radius, target px
    float saddleSensitivity;   //
    float borderThreshold;     //
    float borderTolerance;     //
    int hypotheses;            // live scan: N
    int taps;                  // block taps (1 or 5)
    int hybridSteps;           // hybrid: ± this many hypothesis steps around the precomputed value
    int fixedPointIterations;  // precomputed / hybrid: reprojection iterations
    int focusMode;             // LF_NODE_FOCUS_*
    int flags;                 // LF_NODE_FLAG_*
    int borderCheckCount;      //
    int earlyTerminationSteps; // early, variable-early and random scans
    ivec2 cellMapSize;         // texels of the asset's per-cell focus maps
    int gradientStarts;        // gradient descent
    int pyramidRefineSteps;    // pyramid: ± full-resolution hypotheses around the coarse optimum
    float neededRadius;        // target px: a texel whose ray misses the proxy is scanned only when a covered
                               // pixel lies this close (the filter chain's and the bilinear read's reach)
    float occlusionPenalty;    // occlusion-aware dispersion (FocusSettings::occlusionPenalty)
    float tapSigma;            // edge-aware aggregation (FocusSettings::tapSigma); 0 = off
    int pad0;
};
LF_NODE_STATIC_ASSERT_SIZE(FocusParams, 96)

#ifdef __cplusplus
} // namespace lf::node::shader
#endif

#endif
