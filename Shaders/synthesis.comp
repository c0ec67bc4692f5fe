#version 450
// Novel view: shift-sum of the four nearest views with bilinear weights at the focus map's disparity.
// Texture fetches per output pixel: 4 view taps (hardware bilinear) + 1 map load when the map has the
// output's size, + 4 map loads when it is smaller (focus_map.glsl); a view sample past the border with
// alternate edges reads its 4 texels one by one (edges.glsl). Out-of-image samples follow pc.edges; with
// blend edges, views whose sample falls outside are dropped and the remaining weights renormalised (all
// kept when none is inside). Mirrors CpuRenderer::synthesise.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, std140) uniform ViewSetBlock {
    ViewSet viewSet;
};
layout(set = 0, binding = 2, r32f) uniform readonly image2D focusMap;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D colour;
layout(push_constant) uniform Push {
    SynthesisPush pc;
};

#include "edges.glsl"
#include "focus_map.glsl"

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, pc.outputSize))) {
        return;
    }
    vec2 centre = vec2(pixel) + 0.5;
    float d = focusAt(pixel, pc.outputSize, pc.mapSize);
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
