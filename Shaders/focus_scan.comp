#version 450
// Per-pixel focus scan (thesis Alg. 1): for each focus-map texel, the hypotheses its scan visits, each
// costing the dispersion of the views' colours at the shifted positions (optionally a pinwheel block of
// taps, the cost being the mean of the per-tap dispersions). One thread per texel: no assumption on
// subgroup size. The variant switches are specialisation constants (folded by the driver); every loop
// count is a push constant. Mirrors Source/Render/CpuFocusScan.cpp; docs/method.md defines each variant.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(constant_id = LF_SPEC_SCAN) const int kScan = LF_SCAN_BRUTE;
layout(constant_id = LF_SPEC_METRIC) const int kMetric = LF_METRIC_VARIANCE;
layout(constant_id = LF_SPEC_EDGES) const int kEdges = LF_EDGE_CLAMP;

// The level the scan samples: the views (RGB or YUV), or the pyramid's coarse level of them.
layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, std140) uniform ViewSetBlock { ViewSet viewSet; };
// Disparities; the pyramid's coarse pass writes hypothesis indices instead.
layout(set = 0, binding = 2, r32f) uniform writeonly image2D focusMap;
// Pyramid refinement: the coarse pass' hypothesis indices (other scans do not read it).
layout(set = 0, binding = 3, r32f) uniform readonly image2D coarseIndices;
layout(push_constant) uniform Push { FocusScanPush pc; };

#include "cost_curve.glsl"
#include "dispersion.glsl"
#include "edges.glsl"
#include "scans.glsl"

const vec2 kTaps[5] = vec2[5](vec2(0.0, 0.0), vec2(-1.0, 0.5), vec2(0.5, 1.0), vec2(1.0, -0.5), vec2(-0.5, -1.0));

vec2 gCentre;    // the texel's centre, native px
vec2 gLevelSize; // size of the sampled level, px

float hypothesis(int k) { return pc.rangeMin + (pc.rangeMax - pc.rangeMin) * float(k) / float(pc.hypotheses - 1); }

// Dispersion of the views at native position p and disparity d. Blend edges: samples outside their view
// are left out while at least two remain inside.
float tapDispersion(vec2 p, float d) {
    int inside = 0;
    if (kEdges == LF_EDGE_BLEND) {
        for (int v = 0; v < pc.viewCount; ++v) {
            inside += insideImage((p - d * viewSet.views[v].yz) * pc.levelScale, gLevelSize) ? 1 : 0;
        }
    }
    bool dropOutside = inside >= 2;
    Dispersion dispersion = dispersionBegin();
    for (int v = 0; v < pc.viewCount; ++v) {
        vec4 view = viewSet.views[v];
        vec2 s = (p - d * view.yz) * pc.levelScale;
        if (dropOutside && !insideImage(s, gLevelSize)) {
            continue;
        }
        dispersionAdd(dispersion, sampleView(views, view.x, s, gLevelSize, kEdges), kMetric, pc.distance.xyz);
    }
    return dispersionValue(dispersion, kMetric, pc.distance.xyz);
}

float hypothesisCost(int k) {
    float d = hypothesis(k);
    float cost = 0.0;
    for (int t = 0; t < pc.tapCount; ++t) {
        cost += tapDispersion(gCentre + kTaps[t] * pc.radius, d);
    }
    return cost / float(pc.tapCount);
}

// Brute force: every hypothesis into the streaming curve (saddle, border, argmin).
int scanBruteForce() {
    bool saddle = (pc.flags & LF_FLAG_SADDLE) != 0u;
    bool border = (pc.flags & LF_FLAG_BORDER) != 0u;
    CurveChoice curve = curveBegin();
    for (int k = 0; k < pc.hypotheses; ++k) {
        curveAdd(curve, hypothesisCost(k), pc.hypotheses, saddle, pc.saddleSensitivity, pc.borderCheckCount,
                 pc.borderTolerance);
    }
    return curveFinish(curve, pc.hypotheses, border, pc.borderCheckCount, pc.borderThreshold, pc.borderTolerance);
}

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, pc.mapSize))) {
        return;
    }
    gLevelSize = vec2(textureSize(views, 0).xy);
    gCentre = (vec2(texel) + 0.5) * pc.mapToNative;
    int n = pc.hypotheses;

    int best;
    if (kScan == LF_SCAN_BRUTE || kScan == LF_SCAN_PYRAMID_COARSE) {
        best = scanBruteForce();
    } else {
        if (kScan == LF_SCAN_EARLY) {
            scanForward(n, false, true, pc.earlySteps);
        } else if (kScan == LF_SCAN_VARIABLE) {
            scanForward(n, true, false, pc.earlySteps);
        } else if (kScan == LF_SCAN_VARIABLE_EARLY) {
            scanForward(n, true, true, pc.earlySteps);
        } else if (kScan == LF_SCAN_RANDOM) {
            scanRandom(texel, n, pc.earlySteps);
        } else if (kScan == LF_SCAN_TOP_DOWN) {
            scanTopDown(n);
        } else if (kScan == LF_SCAN_HIERARCHICAL) {
            scanHierarchical(n);
        } else if (kScan == LF_SCAN_GRADIENT) {
            scanGradient(n, pc.gradientStarts);
        } else {
            int coarse = int(imageLoad(coarseIndices, texel / 2).r + 0.5);
            scanRefine(n, coarse, pc.refineSteps);
        }
        best = gBest.index;
    }
    imageStore(focusMap, texel, vec4(kScan == LF_SCAN_PYRAMID_COARSE ? float(best) : hypothesis(best)));
}
