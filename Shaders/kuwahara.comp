#version 450
// Kuwahara filter of the focus map, window 5 x 5: the mean of the least-variant of the four 3 x 3
// quadrants sharing the centre texel; borders clamped. Edge-preserving: a step edge stays a step.
// Mirrors kuwaharaFilter in Render/MapFilters.cpp (same quadrant order, same tie rule, same sums).
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0, r32f) uniform readonly image2D source;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D destination;
layout(push_constant) uniform Push { MapFilterPush pc; };

float at(ivec2 texel) {
    return imageLoad(source, clamp(texel, ivec2(0), pc.size - 1)).r;
}

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, pc.size))) {
        return;
    }
    const ivec2 origins[4] = ivec2[4](ivec2(-2, -2), ivec2(0, -2), ivec2(-2, 0), ivec2(0, 0));
    float bestMean = 0.0;
    float bestVariance = 0.0;
    for (int q = 0; q < 4; ++q) {
        ivec2 origin = texel + origins[q];
        float sum = 0.0;
        for (int dy = 0; dy < 3; ++dy) {
            for (int dx = 0; dx < 3; ++dx) {
                sum += at(origin + ivec2(dx, dy));
            }
        }
        float mean = sum / 9.0;
        float squares = 0.0;
        for (int dy = 0; dy < 3; ++dy) {
            for (int dx = 0; dx < 3; ++dx) {
                float d = at(origin + ivec2(dx, dy)) - mean;
                squares += d * d;
            }
        }
        if (q == 0 || squares < bestVariance) {
            bestMean = mean;
            bestVariance = squares;
        }
    }
    imageStore(destination, texel, vec4(bestMean));
}
