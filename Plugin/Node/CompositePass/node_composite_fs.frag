#version 450
// The node's composite pass: per target pixel, the ray against the proxy, the focus map's disparity (read
// bilinearly; it may be coarser than the target), the four nearest views blended at that 3D point, and a depth
// written to gl_FragDepth (the point's, the proxy surface's, or the far value for a backdrop; always inside
// the host's range), so the ordinary depth test composites it with the host's geometry.
// Samples leaving a view follow the focus settings' edge sampling as the renderer's synthesis does (blend:
// views whose sample falls outside are dropped and the rest renormalised, all kept when none is inside),
// then the occlusion-aware agreement factors (view_blend.h, as the renderer's synthesis) and the instance's
// view fade.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"
#include "composite_params.h"

layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, std140) uniform RaysBlock { ProxyRays rays; };
layout(push_constant, std430) uniform ParamsBlock { CompositeParams params; };
layout(set = 0, binding = 2) uniform sampler2D focusMap;
layout(set = 0, binding = 3, std430) readonly buffer SlotTable { int slotOf[]; };

layout(location = 0) out vec4 colour;

#include "colour_distance.h"
#include "edges.glsl"
#include "node_ray.glsl"
#include "view_blend.h"

float sampleMap(vec2 position) {
    ivec2 size = rays.mapSize;
    vec2 f = position - 0.5;
    vec2 base = floor(f);
    vec2 a = f - base;
    ivec2 i0 = clamp(ivec2(base), ivec2(0), size - 1);
    ivec2 i1 = clamp(ivec2(base) + 1, ivec2(0), size - 1);
    float top = mix(texelFetch(focusMap, i0, 0).r, texelFetch(focusMap, ivec2(i1.x, i0.y), 0).r, a.x);
    float bottom = mix(texelFetch(focusMap, ivec2(i0.x, i1.y), 0).r, texelFetch(focusMap, i1, 0).r, a.x);
    return mix(top, bottom, a.y);
}

void main() {
    vec2 pixel = gl_FragCoord.xy;
    Ray ray = rayThrough(pixel);
    Coverage c = coverageOf(ray);
    if (!c.valid) {
        discard;
    }
    float d = sampleMap((pixel - rays.rectOrigin) / rays.mapScale);
    vec3 p = pointOfDisparity(ray, c, d);
    vec4 cell = gridCell(c.position);
    int edges = params.edges;
    vec4 corners[4];
    vec2 at[4];
    vec3 x[4];
    vec4 weights;
    vec4 inside;
    for (int i = 0; i < 4; ++i) {
        corners[i] = cellCorner(cell, i);
        at[i] = projectIntoView(p, corners[i].y, corners[i].z);
        weights[i] = corners[i].w;
        inside[i] = insideImage(at[i], rays.viewSize) ? 1.0 : 0.0;
        x[i] = resampleView(views, corners[i].x, at[i], rays.viewSize, edges, params.resampling);
    }
    bool dropOutside = edges == LF_EDGE_BLEND && dot(weights, inside) > 0.0;
    vec4 keep = dropOutside ? inside : vec4(1.0);
    vec4 agreement = agreementWeights(x[0], x[1], x[2], x[3], weights, keep, params.blendSigma);
    vec3 sum = vec3(0.0);
    float weight = 0.0; // of the kept views, faded
    float kept = 0.0;   // of the kept views
    for (int i = 0; i < 4; ++i) {
        if (keep[i] == 0.0) {
            continue;
        }
        float w = corners[i].w * agreement[i] * viewFade(at[i]);
        sum += w * x[i];
        weight += w;
        kept += corners[i].w * agreement[i];
    }
    if (weight <= 0.0) {
        discard;
    }
    // The depth of the chosen point or of the proxy's surface (where the ray enters it), kept inside the
    // host's range: content beyond the far plane (a backdrop) or before the near plane never disappears.
    vec3 surface = ray.origin + c.tMin * ray.direction;
    vec4 clip = rays.assetToClip * vec4(params.depthMode == LF_NODE_DEPTH_PROXY ? surface : p, 1.0);
    float depth = clip.w > 0.0 ? clip.z / clip.w : params.depthNear;
    gl_FragDepth = clamp(depth, params.depthMin, params.depthMax);
    colour = vec4(sum / weight, c.alpha * min(weight / kept, 1.0));
}
