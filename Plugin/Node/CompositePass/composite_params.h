// The composite pass' parameter block (CompositePass.cpp, node_composite_fs.frag): how one proxy instance's
// pixels are blended into the host's targets. The rays are the ProxyRays block (node_shared.h). Include
// from GLSL or C++ as node_shared.h; the size is checked on the C++ side.
#ifndef LF_NODE_COMPOSITE_PARAMS_H
#define LF_NODE_COMPOSITE_PARAMS_H

#include "node_shared.h"

#ifdef __cplusplus
namespace lf::node::shader {
#endif

// CompositeParams::depthMode
#define LF_NODE_DEPTH_EXACT 0 // the chosen point's depth
#define LF_NODE_DEPTH_PROXY 1 // the proxy surface's, where the ray enters it
#define LF_NODE_DEPTH_NONE 2  // the far value, not written (the pipeline's depth write is off)

struct CompositeParams {
    int edges;            // out-of-image sampling, LF_EDGE_* (lf_shared.h)
    int depthMode;        // LF_NODE_DEPTH_*
    float depthMin;       // the depth written is clamped to [depthMin, depthMax]: inside the host's range and
    float depthMax;       // short of the far value its depth is cleared to, so the depth test passes there
    float depthNear;      // the depth of a point at or behind the camera (a camera inside the box)
    float blendSigma;     // occlusion-aware blending (view_blend.h, FocusSettings::blendSigma); 0 = off
    int resampling;       // LF_RESAMPLING_* (lf_shared.h, FocusSettings::resampling)
    int footprintSamples; // rays per target pixel at its focus: 1, 4 or 16 (NodeSettings::footprintSamples)
    // Each ray's focus by the views' own disparity (binding 4; NodeSettings::viewDisparityTolerance): the
    // tolerance in disparity px within which a corner view's own disparity agrees with a point; 0 = off.
    float viewDisparityTolerance;
    int viewDisparityDivisor; // view px per texel of the per-view disparity maps
    int pad0;
    int pad1;
};
LF_NODE_STATIC_ASSERT_SIZE(CompositeParams, 48)

#ifdef __cplusplus
} // namespace lf::node::shader
#endif

#endif
