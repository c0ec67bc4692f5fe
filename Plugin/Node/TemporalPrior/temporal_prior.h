// The temporal prior's block (TemporalPrior.hpp, temporal_prior.glsl): the previous frame's rays of one
// instance seen by one camera, whose focus map the focus pass reprojects into the current frame. Include
// from GLSL or C++ after node_shared.h; the size is checked on the C++ side.
#ifndef LF_NODE_TEMPORAL_PRIOR_H
#define LF_NODE_TEMPORAL_PRIOR_H

#include "node_shared.h"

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
    int pad;
};
LF_NODE_STATIC_ASSERT_SIZE(PriorRays, 128)

#ifdef __cplusplus
} // namespace lf::node::shader
#endif

#endif
