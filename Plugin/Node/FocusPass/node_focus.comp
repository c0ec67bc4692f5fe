#version 450
// The node's focus pass: one thread per texel of the screen-space focus map that covers a proxy's screen
// rectangle. Live: the per-pixel scan of thesis Alg. 1 along the host camera's ray (each hypothesis is a
// depth, i.e. a 3D point projected into the four nearest views), with the renderer's scans, dispersion
// metrics, colour distances and edge sampling (Shaders/focus_scan.comp does the same for a novel view on the
// plane). The pyramid is two dispatches: a brute-force scan of a half-resolution map on the views' coarse
// level, then ±refineSteps hypotheses at full resolution around it. Precomputed: the cell's stored focus map
// reprojected to the ray by fixed-point iteration (parallax-mapping style). Hybrid: the precomputed value
// refined by a narrow brute-force scan around it. The scan, metric, edges and colour space are
// specialisation constants; loop counts are push constants (FocusParams, focus_params.h).
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"
#include "focus_params.h"

layout(local_size_x = LF_NODE_GROUP, local_size_y = LF_NODE_GROUP) in;

layout(constant_id = LF_SPEC_SCAN) const int kScan = LF_SCAN_BRUTE;
layout(constant_id = LF_SPEC_METRIC) const int kMetric = LF_METRIC_VARIANCE;
layout(constant_id = LF_SPEC_EDGES) const int kEdges = LF_EDGE_CLAMP;
layout(constant_id = LF_NODE_SPEC_YUV) const bool kYuv = false;

layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, std140) uniform RaysBlock { ProxyRays rays; };
layout(push_constant, std430) uniform ParamsBlock { FocusParams params; };
// Disparities: the focus map, or the pyramid's half-resolution map in its coarse pass.
layout(set = 0, binding = 2, r32f) uniform writeonly image2D focusMap;
layout(set = 0, binding = 3) uniform sampler2DArray cellMaps;
layout(set = 0, binding = 4, std430) readonly buffer SlotTable { int slotOf[]; };
layout(set = 0, binding = 5) uniform sampler2DArray coarseViews; // the views' pyramid level (RGBA16F)
layout(set = 0, binding = 6, r32f) uniform readonly image2D coarseMap; // pyramid refinement: the coarse pass' map

#include "colour_space.glsl"
#include "cost_curve.glsl"
#include "dispersion.glsl"
#include "edges.glsl"
#include "node_ray.glsl"
#include "scans.glsl"

const vec2 kTaps[5] = vec2[5](vec2(0.0, 0.0), vec2(-1.0, 0.5), vec2(0.5, 1.0), vec2(1.0, -0.5), vec2(-0.5, -1.0));
const bool kCoarse = kScan == LF_SCAN_PYRAMID_COARSE;

// The texel being scanned: its target pixel, grid cell and the hypotheses [gLow, gHigh] (gCount of them);
// the sampled level's size in px (the coarse level is half size, rounded up).
vec2 gPixel;
vec2 gLevelSize;
vec4 gCell;
float gLow;
float gHigh;
int gCount;

float hypothesis(int k) { return gLow + (gHigh - gLow) * float(k) / float(max(gCount - 1, 1)); }

// The scale from view px to the sampled level's px.
float levelScale() { return kCoarse ? 0.5 : 1.0; }

vec3 levelSample(float layer, vec2 s) {
    vec3 rgb = kCoarse ? sampleView(coarseViews, layer, s, gLevelSize, kEdges) : sampleView(views, layer, s, gLevelSize, kEdges);
    // Linear, so converting after the bilinear fetch equals fetching converted views; one view array then
    // serves both the scan and the composite.
    return kYuv ? rgbToYuv(rgb) : rgb;
}

// Dispersion of the four views at the asset-space point p. Blend edges: samples outside their view are
// left out while at least two remain inside.
float tapDispersion(vec3 p) {
    vec2 at[4];
    float layer[4];
    int inside = 0;
    for (int i = 0; i < 4; ++i) {
        vec4 corner = cellCorner(gCell, i);
        layer[i] = corner.x;
        at[i] = projectIntoView(p, corner.y, corner.z) * levelScale();
        inside += insideImage(at[i], gLevelSize) ? 1 : 0;
    }
    bool dropOutside = kEdges == LF_EDGE_BLEND && inside >= 2;
    Dispersion dispersion = dispersionBegin();
    for (int i = 0; i < 4; ++i) {
        if (dropOutside && !insideImage(at[i], gLevelSize)) {
            continue;
        }
        dispersionAdd(dispersion, levelSample(layer[i], at[i]), kMetric, params.distanceWeights);
    }
    return dispersionValue(dispersion, kMetric, params.distanceWeights);
}

// Hypothesis k of the texel, averaged over the block taps (the rays through the taps' pixels).
float hypothesisCost(int k) {
    float z = depthOfDisparity(hypothesis(k));
    float sum = 0.0;
    for (int t = 0; t < params.taps; ++t) {
        Ray tap = rayThrough(gPixel + kTaps[t] * params.blockRadius);
        sum += tapDispersion(tap.origin + rayAtDepth(tap, z) * tap.direction);
    }
    return sum / float(params.taps);
}

// Every hypothesis into the streaming curve (saddle, border, argmin), as focus_scan.comp's brute force.
int scanBruteForce() {
    bool saddle = (params.flags & LF_NODE_FLAG_SADDLE) != 0;
    bool border = (params.flags & LF_NODE_FLAG_BORDER) != 0;
    CurveChoice curve = curveBegin();
    for (int k = 0; k < gCount; ++k) {
        curveAdd(curve, hypothesisCost(k), gCount, saddle, params.saddleSensitivity, params.borderCheckCount,
                 params.borderTolerance);
    }
    return curveFinish(curve, gCount, border, params.borderCheckCount, params.borderThreshold,
                       params.borderTolerance);
}

// The live scan of kScan over the hypotheses of the texel; returns a disparity.
float liveScan(ivec2 texel) {
    if (kScan == LF_SCAN_BRUTE || kCoarse) {
        return hypothesis(scanBruteForce());
    }
    int n = gCount;
    if (kScan == LF_SCAN_EARLY) {
        scanForward(n, false, true, params.earlyTerminationSteps);
    } else if (kScan == LF_SCAN_VARIABLE) {
        scanForward(n, true, false, params.earlyTerminationSteps);
    } else if (kScan == LF_SCAN_VARIABLE_EARLY) {
        scanForward(n, true, true, params.earlyTerminationSteps);
    } else if (kScan == LF_SCAN_RANDOM) {
        scanRandom(texel, n, params.earlyTerminationSteps);
    } else if (kScan == LF_SCAN_TOP_DOWN) {
        scanTopDown(n);
    } else if (kScan == LF_SCAN_HIERARCHICAL) {
        scanHierarchical(n);
    } else if (kScan == LF_SCAN_GRADIENT) {
        scanGradient(n, params.gradientStarts);
    } else {
        // Refinement: the coarse texel's disparity as the nearest of this texel's hypotheses (the two
        // texels' disparity intervals differ only where a box clips the ray), then ± refine steps.
        float coarse = imageLoad(coarseMap, texel / 2).r;
        float span = max(gHigh - gLow, 1e-9);
        int centre = clamp(int(floor((coarse - gLow) / span * float(n - 1) + 0.5)), 0, n - 1);
        scanRefine(n, centre, params.pyramidRefineSteps);
    }
    return hypothesis(gBest.index);
}

float cellMapAt(float layer, vec2 texelPosition) {
    ivec2 size = params.cellMapSize;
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
float precomputed(Ray ray, Coverage c, vec2 interval) {
    vec2 centre = gCell.xy + 0.5;
    float layer = gCell.y * (rays.gridSize.x - 1.0) + gCell.x;
    vec2 toMap = vec2(params.cellMapSize) / rays.viewSize;
    float d = 0.5 * (interval.x + interval.y);
    for (int i = 0; i < params.fixedPointIterations; ++i) {
        vec3 p = pointOfDisparity(ray, c, d);
        d = clamp(cellMapAt(layer, projectIntoView(p, centre.x, centre.y) * toMap), interval.x, interval.y);
    }
    return d;
}

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    // The coarse pass covers the map with texels of twice the size (each the centre of a 2 x 2 block).
    ivec2 mapSize = kCoarse ? (rays.mapSize + 1) / 2 : rays.mapSize;
    if (any(greaterThanEqual(texel, mapSize))) {
        return;
    }
    gLevelSize = kCoarse ? vec2(textureSize(coarseViews, 0).xy) : rays.viewSize;
    float texelPixels = kCoarse ? 2.0 * rays.mapScale : rays.mapScale;
    gPixel = rays.rectOrigin + (vec2(texel) + 0.5) * texelPixels;
    Ray ray = rayThrough(gPixel);
    Coverage c = coverageOf(ray);
    vec2 interval = vec2(rays.rangeMin, rays.rangeMax);
    if (c.valid) {
        interval = disparityInterval(ray, c);
    } else {
        c.tMin = -3.4e38; // a texel the proxy does not cover still gets a value the map can be filtered with
        c.tMax = 3.4e38;
    }
    gCell = gridCell(c.position);
    float d;
    if (params.focusMode == LF_NODE_FOCUS_LIVE) {
        gLow = interval.x;
        gHigh = interval.y;
        gCount = params.hypotheses;
        bool fixedFocus = (params.flags & LF_NODE_FLAG_FIXED) != 0;
        d = fixedFocus ? clamp(params.fixedFocus, interval.x, interval.y) : liveScan(texel);
    } else {
        d = precomputed(ray, c, interval);
        if (params.focusMode == LF_NODE_FOCUS_HYBRID) {
            float step = (rays.rangeMax - rays.rangeMin) / float(max(params.hypotheses - 1, 1));
            float halfWidth = float(params.hybridSteps) * step;
            gLow = clamp(d - halfWidth, interval.x, interval.y);
            gHigh = clamp(d + halfWidth, interval.x, interval.y);
            gCount = 2 * params.hybridSteps + 1;
            d = gHigh > gLow ? hypothesis(scanBruteForce()) : d;
        }
    }
    imageStore(focusMap, texel, vec4(d));
}
