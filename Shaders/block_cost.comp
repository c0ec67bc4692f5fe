#version 450
// Mean single-tap dispersion of the four given views per 16 x 16 block and hypothesis: the data of the
// automatic focus range (thesis Alg. 4) and of the best single focus. One workgroup per block, a
// shared-memory reduction per hypothesis. Mirrors CpuRenderer::blockCosts.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_BLOCK_SIZE, local_size_y = LF_BLOCK_SIZE) in;

layout(set = 0, binding = 0) uniform sampler2DArray views;
// A storage buffer, not a uniform block or push constants: the hypothesis count is a loop bound (lf_shared.h
// "Control values").
layout(set = 0, binding = 1, std430) readonly buffer BlockCostBlock {
    ViewSet viewSet;
    BlockCostParams params;
};
layout(set = 0, binding = 2, std430) readonly buffer Disparities { float disparities[]; };
layout(set = 0, binding = 3, std430) writeonly buffer Costs { float costs[]; };

const int kMetric = LF_METRIC_VARIANCE;

#include "colour_distance.h"
#include "welford.h"
#include "dispersion.h"

shared float partial[LF_BLOCK_SIZE * LF_BLOCK_SIZE];

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    uint lane = gl_LocalInvocationIndex;
    bool inside = all(lessThan(pixel, params.imageSize));
    ivec2 blockOrigin = ivec2(gl_WorkGroupID.xy) * LF_BLOCK_SIZE;
    ivec2 blockExtent = min(params.imageSize - blockOrigin, ivec2(LF_BLOCK_SIZE));
    float pixels = float(blockExtent.x * blockExtent.y);
    uint block = gl_WorkGroupID.y * uint(params.blocksX) + gl_WorkGroupID.x;
    vec2 nativeSize = vec2(params.imageSize);
    vec2 centre = vec2(pixel) + 0.5;

    for (int k = 0; k < params.hypotheses; ++k) {
        float d = disparities[k];
        float variance = 0.0;
        if (inside) {
            Dispersion w = dispersionBegin(0);
            for (int v = 0; v < 4; ++v) {
                vec4 view = viewSet.views[v];
                vec3 x = textureLod(views, vec3((centre - d * view.yz) / nativeSize, view.x), 0.0).rgb;
                dispersionAdd(w, x, kMetric, vec3(1.0));
            }
            variance = dispersionValue(w, kMetric, vec3(1.0));
        }
        partial[lane] = variance;
        barrier();
        for (uint stride = (LF_BLOCK_SIZE * LF_BLOCK_SIZE) / 2u; stride > 0u; stride >>= 1u) {
            if (lane < stride) {
                partial[lane] += partial[lane + stride];
            }
            barrier();
        }
        if (lane == 0u) {
            costs[block * uint(params.hypotheses) + uint(k)] = partial[0] / pixels;
        }
        barrier();
    }
}
