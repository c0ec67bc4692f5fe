#version 450
// Per-pixel focus scan (thesis Alg. 1) of a novel view on the camera plane: for each focus-map texel, the
// hypotheses its scan visits, each costing the dispersion of the views' colours at the shifted positions
// (optionally a pinwheel block of taps). One thread per texel: no assumption on subgroup size. The variant
// switches are specialisation constants (folded by the driver); every loop count is in the scan's storage
// buffer (lf_shared.h "Control values"). The
// maths is the shared scan_cost.h and scans.h (the CPU reference runs the same source); this file gathers
// the samples. docs/method.md defines each variant.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(constant_id = LF_SPEC_SCAN) const int kScan = LF_SCAN_BRUTE;
layout(constant_id = LF_SPEC_METRIC) const int kMetric = LF_METRIC_VARIANCE;
layout(constant_id = LF_SPEC_EDGES) const int kEdges = LF_EDGE_CLAMP;
layout(constant_id = LF_SPEC_OCCLUSION) const bool kOcclusion = false;

// The level the scan samples: the views (RGB or YUV), or the pyramid's coarse level of them.
layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, std140) readonly buffer ScanBlock { FocusScanUniforms scan; };
// Disparities; the pyramid's coarse pass writes hypothesis indices instead.
layout(set = 0, binding = 2, r32f) uniform writeonly image2D focusMap;
// Pyramid refinement: the coarse pass' hypothesis indices (other scans do not read it).
layout(set = 0, binding = 3, r32f) uniform readonly image2D coarseIndices;
// The consensus colour at the chosen focus, where LF_FLAG_GUIDE asks for it (the guided filters' guide).
layout(set = 0, binding = 4, rgba16f) uniform writeonly image2D guide;
// Per pass; only arithmetic and the bounds check read it (lf_shared.h "Control values").
layout(push_constant) uniform Push { FocusScanPush pc; };

ScanConstants gScan;
vec2 gCentre; // the texel's centre, native px

#include "colour_distance.h"
#include "welford.h"
#include "cost_curve.h"
#include "edges.glsl"
#include "dispersion.h"
#include "scan_cost.h"
#include "scans.h"

// Shift-sum positions: a point at native p is at p − d·(c − c*, ρ(r − r*)) in view (c, r).
void gatherTap(vec2 offset, float d) {
    vec2 p = gCentre + offset;
    for (int v = 0; v < gScan.viewCount; ++v) {
        gSamplePosition[v] = (p - d * scan.viewSet.views[v].yz) * pc.levelScale;
    }
}

vec3 fetchSample(int v, vec2 s) { return sampleView(views, scan.viewSet.views[v].x, s, gScan.levelSize, kEdges); }

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, pc.mapSize))) {
        return;
    }
    gScan = scan.scan;
    gScan.levelSize = vec2(textureSize(views, 0).xy);
    for (int v = 0; v < gScan.viewCount; ++v) {
        gViewSide[v] = scan.viewSides[v / 4][v % 4];
    }
    gCentre = (vec2(texel) + 0.5) * pc.mapToNative;

    int coarse = kScan == LF_SCAN_PYRAMID_REFINE ? int(imageLoad(coarseIndices, texel / 2).r + 0.5) : 0;
    int best = scanHypotheses(kScan, texel, coarse);
    if (kScan == LF_SCAN_PYRAMID_COARSE) {
        imageStore(focusMap, texel, vec4(float(best)));
        return;
    }
    float d = hypothesisAt(chosenIndex(best));
    imageStore(focusMap, texel, vec4(d));
    if ((gScan.flags & LF_FLAG_GUIDE) != 0u) {
        imageStore(guide, texel, vec4(consensusColour(d), 1.0));
    }
}
