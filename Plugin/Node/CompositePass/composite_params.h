// The composite pass' push constants (CompositePass.cpp, node_composite_fs.frag): how one proxy instance's
// pixels are blended into the host's targets. The rays are the ProxyRays block (node_shared.h). Include
// from GLSL or C++ as node_shared.h; the size is checked on the C++ side.
#ifndef LF_NODE_COMPOSITE_PARAMS_H
#define LF_NODE_COMPOSITE_PARAMS_H

#include "node_shared.h"

#ifdef __cplusplus
namespace lf::node::shader {
#endif

struct CompositeParams {
    int edges;        // out-of-image sampling, LF_EDGE_* (lf_shared.h)
    float blendSigma; // occlusion-aware blending (view_blend.h, FocusSettings::blendSigma); 0 = off
    int pad0;
    int pad1;
};
LF_NODE_STATIC_ASSERT_SIZE(CompositeParams, 16)

#ifdef __cplusplus
} // namespace lf::node::shader
#endif

#endif
