#version 450
// 3 x 3 median of the focus map, clamped at the borders (thesis §3.3: removes salt-and-pepper focus
// errors). Mirrors medianFilter3x3 in Render/MapFilters.cpp.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0, r32f) uniform readonly image2D source;
layout(set = 0, binding = 1, r32f) uniform writeonly image2D destination;
layout(push_constant) uniform Push { MapFilterPush pc; };

void sort2(inout float a, inout float b) {
    float low = min(a, b);
    b = max(a, b);
    a = low;
}

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, pc.size))) {
        return;
    }
    float v[9];
    int i = 0;
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            v[i++] = imageLoad(source, clamp(texel + ivec2(dx, dy), ivec2(0), pc.size - 1)).r;
        }
    }
    // Paeth's median-of-9 exchange network.
    sort2(v[1], v[2]); sort2(v[4], v[5]); sort2(v[7], v[8]);
    sort2(v[0], v[1]); sort2(v[3], v[4]); sort2(v[6], v[7]);
    sort2(v[1], v[2]); sort2(v[4], v[5]); sort2(v[7], v[8]);
    sort2(v[0], v[3]); sort2(v[5], v[8]); sort2(v[4], v[7]);
    sort2(v[3], v[6]); sort2(v[1], v[4]); sort2(v[2], v[5]);
    sort2(v[4], v[7]); sort2(v[4], v[2]); sort2(v[6], v[4]);
    sort2(v[4], v[2]);
    imageStore(destination, texel, vec4(v[4]));
}
