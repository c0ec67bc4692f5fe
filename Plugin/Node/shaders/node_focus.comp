#version 450
// The node's focus pass: one thread per texel of the screen-space focus map that covers a proxy's screen
// rectangle. Live: the per-pixel scan of thesis Alg. 1 along the host camera's ray (each hypothesis is a
// depth, i.e. a 3D point projected into the four nearest views). Precomputed: the cell's stored focus map
// reprojected to the ray by fixed-point iteration (parallax-mapping style). Hybrid: the precomputed value
// refined by a narrow live scan around it. Loop counts are uniforms (see docs/architecture.md).
#extension GL_GOOGLE_include_directive : require
#include "node_shared.h"

layout(local_size_x = LF_NODE_GROUP, local_size_y = LF_NODE_GROUP) in;

layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, std140) uniform FrameBlock { NodeFrame frame; };
layout(set = 0, binding = 2, r32f) uniform writeonly image2D focusMap;
layout(set = 0, binding = 3) uniform sampler2DArray cellMaps;
layout(set = 0, binding = 4, std430) readonly buffer SlotTable { int slotOf[]; };

#include "cost_curve.glsl"
#include "dispersion.glsl"
#include "node_ray.glsl"

const vec2 kTaps[5] = vec2[5](vec2(0.0, 0.0), vec2(-1.0, 0.5), vec2(0.5, 1.0), vec2(1.0, -0.5), vec2(-0.5, -1.0));

// Dispersion of the four views at disparity d, averaged over the block taps (the rays through the taps).
float cost(vec2 pixel, Coverage c, vec4 cell, float d) {
    float z = depthOfDisparity(d);
    float sum = 0.0;
    for (int t = 0; t < frame.counts.y; ++t) {
        Ray tap = rayThrough(pixel + kTaps[t] * frame.scan.x);
        vec3 p = tap.origin + rayAtDepth(tap, z) * tap.direction;
        Welford w = welfordBegin();
        for (int i = 0; i < 4; ++i) {
            vec4 corner = cellCorner(cell, i);
            welfordAdd(w, sampleView(corner, projectIntoView(p, corner.y, corner.z)));
        }
        sum += welfordVariance(w);
    }
    return sum / float(frame.counts.y);
}

// Brute-force scan of n hypotheses over [lo, hi] (end points included) with the robust choice of
// cost_curve.glsl, as Shaders/focus_scan.comp does for a novel view on the plane.
float scan(vec2 pixel, Coverage c, vec4 cell, float lo, float hi, int n) {
    bool saddle = (frame.mode.z & LF_NODE_FLAG_SADDLE) != 0;
    bool border = (frame.mode.z & LF_NODE_FLAG_BORDER) != 0;
    CurveChoice curve = curveBegin();
    for (int k = 0; k < n; ++k) {
        float d = lo + (hi - lo) * float(k) / float(n - 1);
        curveAdd(curve, cost(pixel, c, cell, d), n, saddle, frame.scan.y, frame.mode.w, frame.scan.w);
    }
    int best = curveFinish(curve, n, border, frame.mode.w, frame.scan.z, frame.scan.w);
    return lo + (hi - lo) * float(best) / float(n - 1);
}

float cellMapAt(float layer, vec2 texelPosition) {
    ivec2 size = frame.map.zw;
    vec2 f = texelPosition - 0.5;
    vec2 base = floor(f);
    vec2 a = f - base;
    ivec2 i0 = clamp(ivec2(base), ivec2(0), size - 1);
    ivec2 i1 = clamp(ivec2(base) + 1, ivec2(0), size - 1);
    int l = int(layer);
    float top = mix(texelFetch(cellMaps, ivec3(i0, l), 0).r, texelFetch(cellMaps, ivec3(i1.x, i0.y, l), 0).r, a.x);
    float bottom = mix(texelFetch(cellMaps, ivec3(i0.x, i1.y, l), 0).r, texelFetch(cellMaps, ivec3(i1, l), 0).r, a.x);
    return mix(top, bottom, a.y);
}

// The stored focus map of the ray's grid cell (computed at the cell centre), reprojected: start in the
// middle of the interval, find where the ray's point of that disparity appears in the cell camera, read
// the disparity stored there, repeat. On the plane at the cell centre the first step is already exact.
float precomputed(Ray ray, Coverage c, vec4 cell, vec2 interval) {
    vec2 centre = cell.xy + 0.5;
    float layer = cell.y * (frame.grid.x - 1.0) + cell.x;
    vec2 toMap = vec2(frame.map.zw) / frame.grid.zw;
    float d = 0.5 * (interval.x + interval.y);
    for (int i = 0; i < frame.counts.w; ++i) {
        vec3 p = pointOfDisparity(ray, c, d);
        d = clamp(cellMapAt(layer, projectIntoView(p, centre.x, centre.y) * toMap), interval.x, interval.y);
    }
    return d;
}

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, frame.map.xy))) {
        return;
    }
    vec2 pixel = frame.rect.xy + (vec2(texel) + 0.5) * frame.edge.w;
    Ray ray = rayThrough(pixel);
    Coverage c = coverageOf(ray);
    vec2 interval = vec2(frame.range.x, frame.range.y);
    if (c.valid) {
        interval = disparityInterval(ray, c);
    } else {
        c.tMin = -3.4e38; // a texel the proxy does not cover still gets a value the map can be filtered with
        c.tMax = 3.4e38;
    }
    vec4 cell = gridCell(c.position);
    int n = frame.counts.x;
    float d;
    if (frame.mode.y == LF_NODE_FOCUS_LIVE) {
        d = scan(pixel, c, cell, interval.x, interval.y, n);
    } else {
        d = precomputed(ray, c, cell, interval);
        if (frame.mode.y == LF_NODE_FOCUS_HYBRID) {
            float step = (frame.range.y - frame.range.x) / float(max(n - 1, 1));
            float halfWidth = float(frame.counts.z) * step;
            float lo = clamp(d - halfWidth, interval.x, interval.y);
            float hi = clamp(d + halfWidth, interval.x, interval.y);
            d = hi > lo ? scan(pixel, c, cell, lo, hi, 2 * frame.counts.z + 1) : d;
        }
    }
    imageStore(focusMap, texel, vec4(d));
}
