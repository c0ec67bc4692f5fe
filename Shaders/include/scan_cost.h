// The cost of one hypothesis of one texel (thesis Alg. 1): the dispersion of the views' colours at the
// shifted positions, the mean over the block taps (docs/method.md "Focus scan"). Hosted (lf_shared.h), no
// include guard. The includer includes colour_distance.h, edge_addressing.h and dispersion.h first and
// defines:
//   kMetric, kEdges      LF_METRIC_*, LF_EDGE_* (specialisation constants in GLSL)
//   ScanConstants gScan  filled before the scan
//   void gatherTap(vec2 offset, float d)
//                        gSamplePosition[v] of every dispersion view v for the tap `offset` (in gScan.radius
//                        units times the radius) from the texel's centre at disparity d, in px of the
//                        sampled level
//   vec3 fetchSample(int v, vec2 s)
//                        view v of the sampled level at s, with the edge mode

vec2 gSamplePosition[LF_MAX_VIEWS];

#ifndef __cplusplus
void gatherTap(vec2 offset, float d);
vec3 fetchSample(int v, vec2 s);
#endif

// Disparity of hypothesis k: N evenly spaced over [rangeMin, rangeMax], both ends included.
float hypothesis(int k) {
    return gScan.rangeMin +
           (gScan.rangeMax - gScan.rangeMin) * float(k) / float(max(gScan.hypotheses - 1, 1));
}

// Dispersion of the views at the gathered positions. Blend edges: samples outside their view are left out
// while at least two remain inside.
float tapDispersion() {
    int inside = 0;
    if (kEdges == LF_EDGE_BLEND) {
        for (int v = 0; v < gScan.viewCount; ++v) {
            inside += insideImage(gSamplePosition[v], gScan.levelSize) ? 1 : 0;
        }
    }
    bool dropOutside = inside >= 2;
    Dispersion dispersion = dispersionBegin();
    for (int v = 0; v < gScan.viewCount; ++v) {
        vec2 s = gSamplePosition[v];
        if (dropOutside && !insideImage(s, gScan.levelSize)) {
            continue;
        }
        dispersionAdd(dispersion, fetchSample(v, s), kMetric, vec3(gScan.distance));
    }
    return dispersionValue(dispersion, kMetric, vec3(gScan.distance));
}

// The cost of hypothesis k: the mean of the per-tap dispersions (aggregation of a matching cost, not one
// variance over all taps, which would add the texture's own variation).
float hypothesisCost(int k) {
    float d = hypothesis(k);
    float cost = 0.0f;
    for (int t = 0; t < gScan.tapCount; ++t) {
        gatherTap(kPinwheelTaps[t] * gScan.radius, d);
        cost += tapDispersion();
    }
    return cost / float(gScan.tapCount);
}
