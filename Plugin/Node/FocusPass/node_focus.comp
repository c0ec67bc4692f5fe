#version 450
// The node's focus pass: one thread per texel of the screen-space focus map that covers a proxy's screen
// rectangle. Live: the per-pixel scan of thesis Alg. 1 along the host camera's ray (each hypothesis is a
// depth, i.e. a 3D point projected into the four nearest views), with the renderer's scans, dispersion
// metrics, colour distances and edge sampling (Shaders/focus_scan.comp does the same for a novel view on the
// plane). The pyramid is two dispatches: a brute-force scan of a half-resolution map on the views' coarse
// level, then ±refineSteps hypotheses at full resolution around it. Precomputed: the cell's stored focus map
// reprojected to the ray by fixed-point iteration (parallax-mapping style). Hybrid: the precomputed value
// refined by a narrow brute-force scan around it. The scan, metric, edges and colour space are
// specialisation constants; loop counts are in the item's FocusParams block (focus_params.h).
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"
#include "focus_params.h"
#include "temporal_prior.h"

layout(local_size_x = LF_NODE_FOCUS_GROUP) in;

layout(constant_id = LF_SPEC_SCAN) const int kScan = LF_SCAN_BRUTE;
layout(constant_id = LF_SPEC_METRIC) const int kMetric = LF_METRIC_VARIANCE;
layout(constant_id = LF_SPEC_EDGES) const int kEdges = LF_EDGE_CLAMP;
layout(constant_id = LF_NODE_SPEC_YUV) const bool kYuv = false;
// Variants (Plugin/CMakeLists.txt), macros rather than specialisation constants so that a pipeline without them
// does not contain their code at all (lavapipe compiles a false constant's branches, inlined into every
// hypothesis: several times the scan's own compile time):
//   LF_NODE_WITH_PRIOR   the temporal prior's dispatch: a narrow scan around the previous frame's focus,
//                        reprojected; kScan is then the full scan of the texels where the prior is missing or
//                        no longer fits (node_focus_prior, node_focus_prior_levels);
//   LF_NODE_WITH_LEVELS  the asset has the views' level-of-detail chain (node_focus_levels, ..._prior_levels).
layout(constant_id = LF_SPEC_OCCLUSION) const bool kOcclusion = false;
#ifdef LF_NODE_WITH_PRIOR
layout(constant_id = LF_NODE_SPEC_PRIOR_PASS) const int kPriorPass = LF_NODE_PRIOR_PASS_NARROW; // temporal_prior.h
#endif

layout(set = 0, binding = 0) uniform sampler2DArray views;
// The per-item blocks are storage buffers, not uniform buffers or push constants: lavapipe (Mesa 22.3)
// recompiles, at every bind, a shader whose branches or loop bounds read push constants or uniform
// buffers (its uniform inlining; 100-250 ms a draw at 128 x 128, docs/node.md "Pass timestamps").
layout(set = 0, binding = 1, std140) readonly buffer RaysBlock { ProxyRays rays; };
layout(set = 0, binding = 13, std430) readonly buffer ParamsBlock { FocusParams params; };
// Disparities: the focus map, or the pyramid's half-resolution map in its coarse pass.
layout(set = 0, binding = 2, r32f) uniform writeonly image2D focusMap;
layout(set = 0, binding = 3) uniform sampler2DArray cellMaps;
layout(set = 0, binding = 4, std430) readonly buffer SlotTable { int slotOf[]; };
layout(set = 0, binding = 5) uniform sampler2DArray coarseViews; // the views' pyramid level (RGBA16F)
layout(set = 0, binding = 6, r32f) uniform readonly image2D coarseMap; // pyramid refinement: the coarse pass' map
#define LF_NODE_PRIOR_BINDING 10 // 10, 11, 14-18: the previous map, its rays, the fallback list, the unfiltered
                                 // map written, the previous and the written age maps, the previous unfiltered
                                 // map (temporal_prior.glsl)
// The consensus colour at the chosen focus, where LF_NODE_FLAG_GUIDE asks for it (the weighted median's guide).
layout(set = 0, binding = 12, rgba16f) uniform writeonly image2D guide;

// The texel being scanned: its target pixel and grid cell, the layers of the cell's four views; the scan's
// constants (gScan.rangeMin/rangeMax/hypotheses are the texel's interval: a box clips the ray).
ScanConstants gScan;
vec2 gPixel;
vec4 gCell;
// The views the dispersion compares: the corners of a cell of gScanSpan grid steps from gScanLower. Inside the
// grid (and up to a step outside it) that is the ray's own cell. Where the ray meets the plane D > 1 steps
// outside the grid, it is a cell as wide as D (up to the whole grid) at its border: the composite extrapolates
// the border views' colours D steps there, which multiplies a disparity error by D, so the scan must tell
// disparities apart D times as finely as one step of baseline can (docs/node.md "Rays that leave the grid").
vec2 gScanLower;
vec2 gScanSpan;
float gLayer[4];
vec2 gCornerView[4];   // column, row of each corner
float gSampleLayer[4]; // the layer and view each gathered sample reads: its corner's, or one that saw the point
vec2 gSampleView[4];
#ifdef LF_NODE_WITH_LEVELS
float gSpread; // the target pixel's footprint growth (view_levels.glsl)
float gLevel;  // the views' mip level of the hypothesis being gathered (fractional: between two levels)
#endif

#include "colour_distance.h"
#include "welford.h"
#include "colour_space.h"
#include "cost_curve.h"
#include "edges.glsl"
#include "node_ray.glsl"
#ifdef LF_NODE_WITH_LEVELS
#include "view_levels.glsl"
#endif
#ifdef LF_NODE_WITH_PRIOR
#include "temporal_prior.glsl"
#endif
#include "dispersion.h"
#include "scan_cost.h"
#include "scans.h"

const bool kCoarse = kScan == LF_SCAN_PYRAMID_COARSE;

// The scale from view px to the sampled level's px.
float levelScale() { return kCoarse ? 0.5 : 1.0; }

// The ray through the tap's pixel at the hypothesis' depth, projected into the four views.
// When a corner view did not see the point (its sample within the aperture band of its border), the cell
// slides into the views that did, so the dispersion compares distinct views that saw the same point (DESIGN
// §3 "Captured aperture"); where fewer than two did, the corners keep their own samples and the edge mode.
void gatherTap(vec2 offset, float d) {
    Ray tap = rayThrough(gPixel + offset);
    float z = depthOfDisparity(d);
    vec3 p = tap.origin + rayAtDepth(tap, z) * tap.direction;
#ifdef LF_NODE_WITH_LEVELS
    // The coarse pass scans one level below the fine pass' (levelScale 0.5). Between two levels, as the
    // composite: the nearest level alone costs less on lavapipe (1.24x against 1.51x full-resolution sampling,
    // far dolly at 64 px) but its steps in the cost curve lost the box orbit 0.26 dB (lf_scene_eval_box).
    gLevel = min(viewLevelAt(gSpread, z) + (kCoarse ? 1.0 : 0.0), float(rays.viewLevels - 1));
#endif
    float band = apertureBand();
    bool allSeen = true;
    for (int i = 0; i < 4; ++i) {
        gSampleView[i] = gCornerView[i];
        gSampleLayer[i] = gLayer[i];
        allSeen = allSeen && gLayer[i] >= 0.0 &&
                  seenAt(projectIntoView(p, gCornerView[i].x, gCornerView[i].y), band) >= 0.5;
    }
    if (!allSeen) {
        Aperture aperture = apertureOf(p, band);
        vec2 slid[4];
        bool found = true;
        for (int i = 0; i < 4; ++i) {
            found = found && seeingCornerOf(aperture, gScanLower, gScanSpan, i, slid[i]);
        }
        if (found && slid[0] != slid[3]) {
            for (int i = 0; i < 4; ++i) {
                gSampleView[i] = slid[i];
                gSampleLayer[i] = float(slotOf[int(slid[i].y * rays.gridSize.x + slid[i].x)]);
            }
        }
    }
    for (int i = 0; i < 4; ++i) {
        gSamplePosition[i] = projectIntoView(p, gSampleView[i].x, gSampleView[i].y) * levelScale();
    }
}

vec3 fetchSample(int v, vec2 s) {
#ifdef LF_NODE_WITH_LEVELS
    vec3 rgb = sampleViewAtLod(views, gSampleLayer[v], s / levelScale(), rays.viewSize, gLevel, kEdges);
#else
    vec3 rgb = kCoarse ? sampleView(coarseViews, gSampleLayer[v], s, gScan.levelSize, kEdges)
                       : sampleView(views, gSampleLayer[v], s, gScan.levelSize, kEdges);
#endif
    // Linear, so converting after the bilinear fetch equals fetching converted views; one view array then
    // serves both the scan and the composite.
    return kYuv ? rgbToYuv(rgb) : rgb;
}

#ifdef LF_NODE_WITH_LEVELS
// The pyramid's coarse pass leaves a texel with no more hypotheses than the refinement's window holds (a coarse
// level's spacing, hypothesesAtLevel): the refinement scans all of them instead, and where the coarse map holds
// this mark (the coarse texel decided so, though the fine one has more), all of its own.
const float kCoarseSkipped = -3.0e38;
bool scansWhole() {
    bool pyramid = kScan == LF_SCAN_PYRAMID_COARSE || kScan == LF_SCAN_PYRAMID_REFINE;
    return pyramid && gScan.hypotheses <= 2 * gScan.refineSteps + 1;
}
#endif

// The live scan of kScan over the hypotheses of the texel; returns a disparity.
float liveScan(ivec2 texel) {
    int centre = 0;
#ifdef LF_NODE_WITH_LEVELS
    bool whole = scansWhole() ||
                 (kScan == LF_SCAN_PYRAMID_REFINE && imageLoad(coarseMap, texel / 2).r == kCoarseSkipped);
    if (whole) {
        return kCoarse ? kCoarseSkipped : hypothesisAt(chosenIndex(scanHypotheses(LF_SCAN_BRUTE, texel, 0)));
    }
#endif
    if (kScan == LF_SCAN_PYRAMID_REFINE) {
        // The coarse texel's disparity as the nearest of this texel's hypotheses (the two texels' disparity
        // intervals differ only where a box clips the ray), then ± refine steps.
        float coarse = imageLoad(coarseMap, texel / 2).r;
        float span = max(gScan.rangeMax - gScan.rangeMin, 1e-9);
        centre = clamp(int(floor((coarse - gScan.rangeMin) / span * float(gScan.hypotheses - 1) + 0.5)), 0,
                       gScan.hypotheses - 1);
    }
    int best = scanHypotheses(kScan, texel, centre);
    // The coarse pass' value is only where the refinement starts: refined at full resolution, as the renderer.
    return kCoarse ? hypothesis(best) : hypothesisAt(chosenIndex(best));
}

#ifdef LF_NODE_WITH_PRIOR
// The live scan with the temporal prior: ± priorRays.steps hypotheses (of the live spacing, on the full scan's
// own hypotheses) around the reprojected prior. Where the lowest cost lies at an end of that window the minimum
// has moved: the scan follows the descent beyond it, a hypothesis at a time, for up to priorRays.followSteps.
// Where the prior is missing, or the cost of a covered texel still falls after those, the prior no longer fits:
// the narrow dispatch lists the texel (kListed: nothing written) and the fallback dispatch scans it in full.
// Off its tile's turn (temporal.scanPeriod) a covered texel whose reprojection settled keeps that value unscanned.
const float kListed = -3.0e38;

float priorScan(ivec2 texel, Ray ray, Coverage c, vec2 interval) {
    if (kPriorPass == LF_NODE_PRIOR_PASS_FALLBACK) {
        return hypothesisAt(chosenIndex(scanHypotheses(kScan, texel, 0)));
    }
    float prior;
    if (refreshTurn(texel)) {
        listForFullScan(texel); // a still camera's refresh: this tile's turn for the full scan
        return kListed;
    }
    bool settled;
    ivec2 source;
    if (reprojectPrior(ray, c, interval, prior, settled, source)) {
        float kept;
        // Not this tile's turn: the settled prior as it is (temporal_prior.h). A texel the proxy does not
        // cover takes turns too, keeping its pixel's previous value: scanned every frame, the ring of them
        // around a small proxy (where the rectangle's rounding and the filters' reach take in pixels it does
        // not cover) held the narrow scan in every SIMD row at its border.
        if (settled && keepsPrior(texel, source, interval, kept)) {
            return kept;
        }
        int n = gScan.hypotheses;
        float span = max(gScan.rangeMax - gScan.rangeMin, 1e-9);
        int centre = clamp(int(floor((prior - gScan.rangeMin) / span * float(n - 1) + 0.5)), 0, n - 1);
        int steps = priorRays.steps;
        gScan.refineSteps = steps;
        int k = scanHypotheses(LF_SCAN_PYRAMID_REFINE, texel, centre);
        int towards = k == centre - steps && k > 0 ? -1 : (k == centre + steps && k < n - 1 ? 1 : 0);
        for (int extra = 0; extra < priorRays.followSteps && towards != 0; ++extra) {
            visit(k + towards); // gBest moves there only where the cost is lower
            if (gBest.index != k + towards) {
                towards = 0; // the cost rose: k is the minimum
            } else {
                k += towards;
                towards = k > 0 && k < n - 1 ? towards : 0;
            }
        }
        // A texel the proxy does not cover only feeds its covered neighbours' filters and bilinear reads: the
        // narrow scan's choice will do.
        // Refined between hypotheses as the full scan's choice is (sub-step refinement, where on), so a static
        // camera's prior converges to the full scan's focus.
        if (towards == 0 || !c.valid) {
            return hypothesisAt(chosenIndex(k));
        }
    }
    listForFullScan(texel);
    return kListed;
}
#endif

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

// Whether a covered pixel lies within `radius` target px of `pixel` (a 5 x 5 lattice over the square; the
// covered region is convex, so only a sliver thinner than a lattice step could slip between the samples).
bool nearCoverage(vec2 pixel, float radius) {
    for (int y = -2; y <= 2; ++y) {
        for (int x = -2; x <= 2; ++x) {
            if (coverageOf(rayThrough(pixel + vec2(x, y) * (0.5 * radius))).valid) {
                return true;
            }
        }
    }
    return false;
}

void main() {
    // The coarse pass covers the map with texels of twice the size (each the centre of a 2 x 2 block).
    ivec2 mapSize = kCoarse ? (rays.mapSize + 1) / 2 : rays.mapSize;
#ifdef LF_NODE_WITH_PRIOR
    const bool kNarrowPrior = kPriorPass == LF_NODE_PRIOR_PASS_NARROW;
#else
    const bool kNarrowPrior = false;
#endif
    uint invocation = gl_WorkGroupID.x * uint(LF_NODE_FOCUS_GROUP) + gl_LocalInvocationIndex;
    uint stride = uint(LF_NODE_FOCUS_ROW_STRIDE(mapSize.x, kNarrowPrior));
    ivec2 texel = ivec2(invocation % stride, invocation / stride);
#ifdef LF_NODE_WITH_PRIOR
    // The prior's fallback dispatch runs over the list of texels the narrow one left.
    if (kPriorPass == LF_NODE_PRIOR_PASS_FALLBACK && !listedTexel(texel)) {
        return;
    }
#endif
    if (any(greaterThanEqual(texel, mapSize))) {
        return;
    }
    gScan.distance = vec4(params.distanceWeights, 0.0);
    gScan.levelSize = kCoarse ? vec2(textureSize(coarseViews, 0).xy) : rays.viewSize;
    gScan.radius = params.blockRadius;
    gScan.tapCount = params.taps;
    gScan.viewCount = 4;
    gScan.flags = ((params.flags & LF_NODE_FLAG_SADDLE) != 0 ? LF_FLAG_SADDLE : 0u) |
                  ((params.flags & LF_NODE_FLAG_BORDER) != 0 ? LF_FLAG_BORDER : 0u) |
                  ((params.flags & LF_NODE_FLAG_SUB_STEP) != 0 ? LF_FLAG_SUB_STEP : 0u);
    gScan.saddleSensitivity = params.saddleSensitivity;
    gScan.borderThreshold = params.borderThreshold;
    gScan.borderTolerance = params.borderTolerance;
    gScan.borderCheckCount = params.borderCheckCount;
    gScan.earlySteps = params.earlyTerminationSteps;
    gScan.gradientStarts = params.gradientStarts;
    gScan.refineSteps = params.pyramidRefineSteps;
    gScan.occlusionPenalty = params.occlusionPenalty;
    gScan.tapSigma = params.tapSigma;
    float texelPixels = kCoarse ? 2.0 * rays.mapScale : rays.mapScale;
    gPixel = rays.rectOrigin + (vec2(texel) + 0.5) * texelPixels;
    Ray ray = rayThrough(gPixel);
#ifdef LF_NODE_WITH_LEVELS
    gSpread = viewLevelSpread(gPixel);
#endif
    Coverage c = coverageOf(ray);
    vec2 interval = vec2(rays.rangeMin, rays.rangeMax);
    if (c.valid) {
        interval = disparityInterval(ray, c);
    } else {
        // A texel the proxy does not cover is read only by covered pixels' filters and bilinear reads: it
        // is scanned (over the whole range) when one is near, else it costs nothing but this test.
        float reach = params.neededRadius + (kCoarse ? rays.mapScale : 0.0); // a coarse texel spans two
#ifdef LF_NODE_WITH_PRIOR
        // Off its tile's turn it keeps its pixel's previous value (no guide colour to write: a guided chain
        // decides in priorScan, after the setup the colour needs).
        float kept;
        if (kPriorPass == LF_NODE_PRIOR_PASS_NARROW && params.focusMode == LF_NODE_FOCUS_LIVE &&
            (params.flags & (LF_NODE_FLAG_FIXED | LF_NODE_FLAG_GUIDE)) == 0 && keepsUncovered(texel, kept)) {
            imageStore(focusMap, texel, vec4(kept));
            storeRaw(texel, kept);
            return;
        }
#endif
        if (!nearCoverage(gPixel, reach)) {
            imageStore(focusMap, texel, vec4(0.5 * (rays.rangeMin + rays.rangeMax)));
#ifdef LF_NODE_WITH_PRIOR
            gAge = kNeverKept; // not a scanned value: a later texel on this pixel scans
            storeRaw(texel, 0.5 * (rays.rangeMin + rays.rangeMax));
#endif
            return;
        }
        c.tMin = -3.4e38;
        c.tMax = 3.4e38;
    }
    gCell = gridCell(c.position);
    vec2 last = rays.gridSize - 1.0;
    vec2 outside = max(max(-c.position, c.position - last), vec2(0.0));
    gScanSpan = clamp(ceil(outside - 1e-3), vec2(1.0), max(last, vec2(1.0)));
    gScanLower = mix(gCell.xy, mix(vec2(0.0), last - gScanSpan, greaterThan(c.position, last)),
                     greaterThan(gScanSpan, vec2(1.0)));
    for (int i = 0; i < 4; ++i) {
        gCornerView[i] = gScanLower + vec2(float(i & 1), float(i >> 1)) * gScanSpan;
        gLayer[i] = float(slotOf[int(gCornerView[i].y * rays.gridSize.x + gCornerView[i].x)]);
        gViewSide[i] = ((i & 1) != 0 ? LF_SIDE_RIGHT : 0) | (i >= 2 ? LF_SIDE_BOTTOM : 0);
    }
    float d;
    if (params.focusMode == LF_NODE_FOCUS_LIVE) {
        gScan.rangeMin = interval.x;
        gScan.rangeMax = interval.y;
        gScan.hypotheses = params.hypotheses;
#ifdef LF_NODE_WITH_LEVELS
        if ((params.flags & LF_NODE_FLAG_LEVEL_SPACING) != 0) {
            gScan.hypotheses =
                hypothesesAtLevel(params.hypotheses, gSpread, interval, max(gScanSpan.x, gScanSpan.y));
        }
#endif
        bool fixedFocus = (params.flags & LF_NODE_FLAG_FIXED) != 0;
#ifdef LF_NODE_WITH_PRIOR
        d = fixedFocus ? clamp(params.fixedFocus, interval.x, interval.y) : priorScan(texel, ray, c, interval);
#else
        d = fixedFocus ? clamp(params.fixedFocus, interval.x, interval.y) : liveScan(texel);
#endif
    } else {
        d = precomputed(ray, c, interval);
#ifdef LF_NODE_WITH_PRIOR
        float prior;
        bool settled;
        ivec2 source;
        if (reprojectPrior(ray, c, interval, prior, settled, source)) {
            d = prior; // hybrid: the narrow scan around the previous frame's focus where there is one
        }
#endif
        if (params.focusMode == LF_NODE_FOCUS_HYBRID) {
            float step = (rays.rangeMax - rays.rangeMin) / float(max(params.hypotheses - 1, 1));
            float halfWidth = float(params.hybridSteps) * step;
            gScan.rangeMin = clamp(d - halfWidth, interval.x, interval.y);
            gScan.rangeMax = clamp(d + halfWidth, interval.x, interval.y);
            gScan.hypotheses = 2 * params.hybridSteps + 1;
            d = gScan.rangeMax > gScan.rangeMin ? hypothesis(scanHypotheses(LF_SCAN_BRUTE, texel, 0)) : d;
        }
    }
#ifdef LF_NODE_WITH_PRIOR
    if (d == kListed) {
        return; // the fallback dispatch writes it
    }
#endif
    imageStore(focusMap, texel, vec4(d));
#ifdef LF_NODE_WITH_PRIOR
    storeRaw(texel, d);
#endif
    if (!kCoarse && (params.flags & LF_NODE_FLAG_GUIDE) != 0) {
        imageStore(guide, texel, vec4(consensusColour(d), 1.0));
    }
}
