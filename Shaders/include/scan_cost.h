// The cost of one hypothesis of one texel (thesis Alg. 1): the dispersion of the views' colours at the
// shifted positions, aggregated over the block taps (docs/method.md "Focus scan"). Hosted (lf_shared.h), no
// include guard. The includer includes colour_distance.h, edge_addressing.h and dispersion.h first and
// defines:
//   kMetric, kEdges      LF_METRIC_*, LF_EDGE_* (specialisation constants in GLSL)
//   kOcclusion           bool: occlusion-aware dispersion (a specialisation constant in GLSL)
//   ScanConstants gScan  filled before the scan
//   gViewSide[v]         LF_SIDE_* of each dispersion view, filled before the scan
//   void gatherTap(vec2 offset, float d)
//                        gSamplePosition[v] of every dispersion view v for the tap `offset` (native px, the
//                        pinwheel tap times the radius) from the texel's centre at disparity d, in px of
//                        the sampled level
//   vec3 fetchSample(int v, vec2 s)
//                        view v of the sampled level at s, with the edge mode

vec2 gSamplePosition[LF_MAX_VIEWS];
int gViewSide[LF_MAX_VIEWS];

#ifndef __cplusplus
void gatherTap(vec2 offset, float d);
vec3 fetchSample(int v, vec2 s);
#endif

// Disparity at hypothesis index k (fractional after sub-step refinement): N evenly spaced over
// [rangeMin, rangeMax], both ends included.
float hypothesisAt(float k) {
    return gScan.rangeMin + (gScan.rangeMax - gScan.rangeMin) * k / float(max(gScan.hypotheses - 1, 1));
}
float hypothesis(int k) {
    return hypothesisAt(float(k));
}

// One tap's dispersion over all its samples and over each leave-one-quadrant-out subset of the views (all
// but the views in quadrant q of the block around the novel position, LF_SIDE_* bits: for 4 views, each
// triple), and the samples' means. A subset with fewer than three samples is missing. Not half-sets: a
// pair of views in one column or row measures disparity along one axis only, so on texture that varies
// along the other every hypothesis matches (measured: -7.6 dB on cotton at stride 8).
struct TapCost {
    float everyView;
    vec4 subsets; // subset q's dispersion (occlusion-aware dispersion only)
    vec4 missing; // 1 where that subset has fewer than three samples
    vec3 mean;    // of all samples
    vec3 subsetMean[4];
};

// The samples of the gathered positions. Blend edges: samples outside their view are left out while at
// least two remain inside.
TapCost tapCost() {
    int inside = 0;
    if (kEdges == LF_EDGE_BLEND) {
        for (int v = 0; v < gScan.viewCount; ++v) {
            inside += insideImage(gSamplePosition[v], gScan.levelSize) ? 1 : 0;
        }
    }
    bool dropOutside = inside >= 2;
    vec3 weights = vec3(gScan.distance);
    Dispersion every = dispersionBegin(0);
    // Subset q: every view outside quadrant q (LF_SIDE_* bits of the view), i.e. for 4 views each triple.
    Dispersion subset0 = dispersionBegin(1);
    Dispersion subset1 = dispersionBegin(2);
    Dispersion subset2 = dispersionBegin(3);
    Dispersion subset3 = dispersionBegin(4);
    vec3 sum = vec3(0.0f);
    vec3 quadrantSum[4];
    for (int q = 0; q < 4; ++q) {
        quadrantSum[q] = vec3(0.0f);
    }
    for (int v = 0; v < gScan.viewCount; ++v) {
        vec2 s = gSamplePosition[v];
        if (dropOutside && !insideImage(s, gScan.levelSize)) {
            continue;
        }
        vec3 x = fetchSample(v, s);
        dispersionAdd(every, x, kMetric, weights);
        sum += x;
        if (kOcclusion) {
            int quadrant = gViewSide[v];
            quadrantSum[quadrant] += x;
            if (quadrant != 0) {
                dispersionAdd(subset0, x, kMetric, weights);
            }
            if (quadrant != 1) {
                dispersionAdd(subset1, x, kMetric, weights);
            }
            if (quadrant != 2) {
                dispersionAdd(subset2, x, kMetric, weights);
            }
            if (quadrant != 3) {
                dispersionAdd(subset3, x, kMetric, weights);
            }
        }
    }
    TapCost c;
    c.everyView = dispersionValue(every, kMetric, weights);
    c.mean = sum / float(max(every.count, 1));
    c.subsets = vec4(0.0f);
    c.missing = vec4(1.0f);
    for (int q = 0; q < 4; ++q) {
        c.subsetMean[q] = c.mean;
    }
    if (kOcclusion) {
        c.subsets =
            vec4(dispersionValue(subset0, kMetric, weights), dispersionValue(subset1, kMetric, weights),
                 dispersionValue(subset2, kMetric, weights), dispersionValue(subset3, kMetric, weights));
        c.missing = vec4(subset0.count < 3 ? 1.0f : 0.0f, subset1.count < 3 ? 1.0f : 0.0f,
                         subset2.count < 3 ? 1.0f : 0.0f, subset3.count < 3 ? 1.0f : 0.0f);
        c.subsetMean[0] = (sum - quadrantSum[0]) / float(max(subset0.count, 1));
        c.subsetMean[1] = (sum - quadrantSum[1]) / float(max(subset1.count, 1));
        c.subsetMean[2] = (sum - quadrantSum[2]) / float(max(subset2.count, 1));
        c.subsetMean[3] = (sum - quadrantSum[3]) / float(max(subset3.count, 1));
    }
    return c;
}

// Occlusion-aware dispersion: which of all (-1) or the subsets 0..3 a hypothesis is costed by. A subset
// wins where, times the penalty, it disperses less than all of the views: where one view (quadrant) sees an
// occluder, the views that see the point still agree.
int chosenSet(float everyView, vec4 subsets, vec4 missing) {
    int chosen = -1;
    float best = everyView;
    for (int h = 0; h < 4; ++h) {
        float value = gScan.occlusionPenalty * subsets[h];
        if (missing[h] == 0.0f && value < best) {
            best = value;
            chosen = h;
        }
    }
    return chosen;
}

// The cost of hypothesis k: the per-tap dispersions averaged over the taps (aggregation of a matching cost,
// not one variance over all taps, which would add the texture's own variation). Edge-aware aggregation
// (tapSigma > 0) weights tap t by exp(-d / tapSigma), d the colour distance of its mean from the centre
// tap's, so taps across a colour edge count less. Occlusion-aware dispersion costs each subset the same
// way and takes the cheapest set (chosenSet); a subset missing at any tap is not a candidate.
float hypothesisCost(int k) {
    float d = hypothesis(k);
    vec3 weights = vec3(gScan.distance);
    float everyView = 0.0f;
    vec4 subsets = vec4(0.0f);
    vec4 missing = vec4(0.0f);
    float total = 0.0f;
    vec3 centre = vec3(0.0f);
    for (int t = 0; t < gScan.tapCount; ++t) {
        gatherTap(kPinwheelTaps[t] * gScan.radius, d);
        TapCost c = tapCost();
        float w = 1.0f;
        if (t == 0) {
            centre = c.mean;
        } else if (gScan.tapSigma > 0.0f) {
            w = exp(-colourDistance(c.mean - centre, weights) / gScan.tapSigma);
        }
        everyView += w * c.everyView;
        subsets += w * c.subsets;
        missing += c.missing;
        total += w;
    }
    if (!kOcclusion) {
        return everyView / total;
    }
    int chosen = chosenSet(everyView, subsets, missing);
    return (chosen < 0 ? everyView : gScan.occlusionPenalty * subsets[chosen]) / total;
}

// The colour the views agree on at disparity d at the texel's centre: the mean of all samples, or with
// occlusion-aware dispersion of the set that wins there. The edge-aware filters' guide.
vec3 consensusColour(float d) {
    gatherTap(vec2(0.0f), d);
    TapCost c = tapCost();
    int chosen = kOcclusion ? chosenSet(c.everyView, c.subsets, c.missing) : -1;
    return chosen < 0 ? c.mean : c.subsetMean[chosen];
}
