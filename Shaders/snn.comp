#version 450
// Symmetric nearest neighbour filter of the focus map, window 3 x 3: of each pair of texels opposite
// across the centre, the one closer in value to the centre (the first on a tie); the mean of the four.
// Borders clamped. Mirrors symmetricNearestNeighbourFilter in Render/MapFilters.cpp.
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
    const ivec2 pairs[4] = ivec2[4](ivec2(-1, -1), ivec2(0, -1), ivec2(1, -1), ivec2(-1, 0));
    float centre = imageLoad(source, texel).r;
    float sum = 0.0;
    for (int i = 0; i < 4; ++i) {
        float a = at(texel + pairs[i]);
        float b = at(texel - pairs[i]);
        sum += abs(a - centre) <= abs(b - centre) ? a : b;
    }
    imageStore(destination, texel, vec4(sum * 0.25));
}
