#version 450
// Novel view: shift-sum of the four nearest views with bilinear weights at the focus map's disparity.
// The map may be smaller than the output; it is read bilinearly by hand (R32F linear filtering is
// optional in Vulkan). Out-of-image samples follow pc.edges (edges.glsl); with blend edges, views whose
// sample falls outside are dropped and the remaining weights renormalised (all kept when none is inside).
// Mirrors CpuRenderer::synthesise.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, std140) uniform ViewSetBlock { ViewSet viewSet; };
layout(set = 0, binding = 2, r32f) uniform readonly image2D focusMap;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D colour;
layout(push_constant) uniform Push { SynthesisPush pc; };

#include "edges.glsl"

float sampleMap(vec2 position) {
    vec2 f = position - 0.5;
    vec2 base = floor(f);
    vec2 a = f - base;
    ivec2 i0 = clamp(ivec2(base), ivec2(0), pc.mapSize - 1);
    ivec2 i1 = clamp(ivec2(base) + 1, ivec2(0), pc.mapSize - 1);
    float top = mix(imageLoad(focusMap, i0).r, imageLoad(focusMap, ivec2(i1.x, i0.y)).r, a.x);
    float bottom = mix(imageLoad(focusMap, ivec2(i0.x, i1.y)).r, imageLoad(focusMap, i1).r, a.x);
    return mix(top, bottom, a.y);
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, pc.outputSize))) {
        return;
    }
    vec2 centre = vec2(pixel) + 0.5;
    float d = sampleMap(centre * vec2(pc.mapSize) / vec2(pc.outputSize));
    float insideWeight = 0.0;
    if (pc.edges == LF_EDGE_BLEND) {
        for (int v = 0; v < 4; ++v) {
            vec4 view = viewSet.views[v];
            insideWeight += insideImage(centre - d * view.yz, pc.nativeSize) ? view.w : 0.0;
        }
    }
    bool dropOutside = insideWeight > 0.0;
    vec3 sum = vec3(0.0);
    for (int v = 0; v < 4; ++v) {
        vec4 view = viewSet.views[v];
        vec2 s = centre - d * view.yz;
        if (dropOutside && !insideImage(s, pc.nativeSize)) {
            continue;
        }
        sum += view.w * sampleView(views, view.x, s, pc.nativeSize, pc.edges);
    }
    imageStore(colour, pixel, vec4(dropOutside ? sum / insideWeight : sum, 1.0));
}
