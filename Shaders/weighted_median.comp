#version 450
// Colour-guided weighted median of the focus map, window 5 x 5, borders clamped: each neighbour weighted by
// how closely its guide colour matches the centre's (Shaders/include/weighted_median.h, shared with
// weightedMedianFilter in Render/MapFilters.cpp).
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0, r32f) uniform readonly image2D source;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D destination;
layout(set = 0, binding = 2, rgba16f) uniform readonly image2D guide;
layout(push_constant) uniform Push { MapFilterPush pc; };

#include "colour_distance.h"
#include "weighted_median.h"

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, pc.size))) {
        return;
    }
    vec3 centre = imageLoad(guide, texel).rgb;
    float values[LF_WEIGHTED_MEDIAN_TAPS];
    float weights[LF_WEIGHTED_MEDIAN_TAPS];
    int n = 0;
    for (int dy = -LF_WEIGHTED_MEDIAN_RADIUS; dy <= LF_WEIGHTED_MEDIAN_RADIUS; ++dy) {
        for (int dx = -LF_WEIGHTED_MEDIAN_RADIUS; dx <= LF_WEIGHTED_MEDIAN_RADIUS; ++dx) {
            ivec2 q = clamp(texel + ivec2(dx, dy), ivec2(0), pc.size - 1);
            values[n] = imageLoad(source, q).r;
            weights[n] = guideWeight(centre, imageLoad(guide, q).rgb, pc.guideSigma);
            ++n;
        }
    }
    imageStore(destination, texel, vec4(weightedMedian(values, weights, n)));
}
