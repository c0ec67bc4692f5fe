#version 450
// Novel view: shift-sum of the four nearest views with bilinear weights at the focus map's disparity.
// Texture fetches per output pixel: 4 view taps (hardware bilinear; 4 x 16 texel fetches with Catmull-Rom
// resampling, params.resampling) + 1 map load when the map has the
// output's size, + 4 map loads when it is smaller (focus_map.glsl); a view sample past the border with
// alternate edges reads its 4 texels one by one (edges.glsl). Out-of-image samples follow params.edges; with
// blend edges, views whose sample falls outside are dropped and the remaining weights renormalised (all
// kept when none is inside). Occlusion-aware blending (params.blendSigma > 0) also weights each view by its
// agreement with the consensus colour (view_blend.h, shared with CpuRenderer::synthesise and the node).
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0) uniform sampler2DArray views;
// A storage buffer, not a uniform block or push constants: the edge mode, resampling and blend sigma decide
// branches (lf_shared.h "Control values").
layout(set = 0, binding = 1, std430) readonly buffer SynthesisBlock {
    ViewSet viewSet;
    SynthesisParams params;
};
layout(set = 0, binding = 2, r32f) uniform readonly image2D focusMap;
layout(set = 0, binding = 3, rgba32f) uniform writeonly image2D colour;

#include "colour_distance.h"
#include "edges.glsl"
#include "focus_map.glsl"
#include "view_blend.h"

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, params.outputSize))) {
        return;
    }
    vec2 centre = vec2(pixel) + 0.5;
    float d = focusAt(pixel, params.outputSize, params.mapSize);
    vec3 x[4];
    vec4 weights;
    vec4 inside;
    for (int v = 0; v < 4; ++v) {
        vec4 view = viewSet.views[v];
        vec2 s = centre - d * view.yz;
        weights[v] = view.w;
        inside[v] = insideImage(s, params.nativeSize) ? 1.0 : 0.0;
        x[v] = resampleView(views, view.x, s, params.nativeSize, params.edges, params.resampling);
    }
    bool dropOutside = params.edges == LF_EDGE_BLEND && dot(weights, inside) > 0.0;
    vec4 keep = dropOutside ? inside : vec4(1.0);
    vec4 w = weights * agreementWeights(x[0], x[1], x[2], x[3], weights, keep, params.blendSigma);
    vec3 sum = w.x * x[0] + w.y * x[1] + w.z * x[2] + w.w * x[3];
    bool renormalise = dropOutside || params.blendSigma > 0.0;
    imageStore(colour, pixel, vec4(renormalise ? sum / (w.x + w.y + w.z + w.w) : sum, 1.0));
}
