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
float hypothesis(int k) { return hypothesisAt(float(k)); }

// One tap's dispersion over all its samples and over each half-set of the views (left, right, top, bottom of
// the novel position: LF_SIDE_*), and the samples' means. A half with fewer than two samples is missing.
struct TapCost {
    float everyView;
    vec4 halves;  // left, right, top, bottom (occlusion-aware dispersion only)
    vec4 missing; // 1 where that half has fewer than two samples
    vec3 mean;    // of all samples
    vec3 halfMean[4];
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
    Dispersion left = dispersionBegin(1);
    Dispersion right = dispersionBegin(2);
    Dispersion top = dispersionBegin(3);
    Dispersion bottom = dispersionBegin(4);
    vec3 sum = vec3(0.0f);
    vec3 sumLeft = vec3(0.0f);
    vec3 sumTop = vec3(0.0f);
    for (int v = 0; v < gScan.viewCount; ++v) {
        vec2 s = gSamplePosition[v];
        if (dropOutside && !insideImage(s, gScan.levelSize)) {
            continue;
        }
        vec3 x = fetchSample(v, s);
        dispersionAdd(every, x, kMetric, weights);
        sum += x;
        if (kOcclusion) {
            if ((gViewSide[v] & LF_SIDE_RIGHT) != 0) {
                dispersionAdd(right, x, kMetric, weights);
            } else {
                dispersionAdd(left, x, kMetric, weights);
                sumLeft += x;
            }
            if ((gViewSide[v] & LF_SIDE_BOTTOM) != 0) {
                dispersionAdd(bottom, x, kMetric, weights);
            } else {
                dispersionAdd(top, x, kMetric, weights);
                sumTop += x;
            }
        }
    }
    TapCost c;
    c.everyView = dispersionValue(every, kMetric, weights);
    c.mean = sum / float(max(every.count, 1));
    c.halves = vec4(0.0f);
    c.missing = vec4(1.0f);
    c.halfMean[0] = c.mean;
    c.halfMean[1] = c.mean;
    c.halfMean[2] = c.mean;
    c.halfMean[3] = c.mean;
    if (kOcclusion) {
        c.halves = vec4(dispersionValue(left, kMetric, weights), dispersionValue(right, kMetric, weights),
                        dispersionValue(top, kMetric, weights), dispersionValue(bottom, kMetric, weights));
        c.missing = vec4(left.count < 2 ? 1.0f : 0.0f, right.count < 2 ? 1.0f : 0.0f, top.count < 2 ? 1.0f : 0.0f,
                         bottom.count < 2 ? 1.0f : 0.0f);
        c.halfMean[0] = sumLeft / float(max(left.count, 1));
        c.halfMean[1] = (sum - sumLeft) / float(max(right.count, 1));
        c.halfMean[2] = sumTop / float(max(top.count, 1));
        c.halfMean[3] = (sum - sumTop) / float(max(bottom.count, 1));
    }
    return c;
}

// Occlusion-aware dispersion: which of all (-1) or the half-sets 0..3 a hypothesis is costed by. A half
// wins where, times the penalty, it disperses less than all of the views: where one or two views see an
// occluder, the views that see the point still agree.
int chosenSet(float everyView, vec4 halves, vec4 missing) {
    int chosen = -1;
    float best = everyView;
    for (int h = 0; h < 4; ++h) {
        float value = gScan.occlusionPenalty * halves[h];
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
// tap's, so taps across a colour edge count less. Occlusion-aware dispersion costs each half-set the same
// way and takes the cheapest set (chosenSet); a half missing at any tap is not a candidate.
float hypothesisCost(int k) {
    float d = hypothesis(k);
    vec3 weights = vec3(gScan.distance);
    float everyView = 0.0f;
    vec4 halves = vec4(0.0f);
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
        halves += w * c.halves;
        missing += c.missing;
        total += w;
    }
    if (!kOcclusion) {
        return everyView / total;
    }
    int chosen = chosenSet(everyView, halves, missing);
    return (chosen < 0 ? everyView : gScan.occlusionPenalty * halves[chosen]) / total;
}

// The colour the views agree on at disparity d at the texel's centre: the mean of all samples, or with
// occlusion-aware dispersion of the set that wins there. The edge-aware filters' guide.
vec3 consensusColour(float d) {
    gatherTap(vec2(0.0f), d);
    TapCost c = tapCost();
    int chosen = kOcclusion ? chosenSet(c.everyView, c.halves, c.missing) : -1;
    return chosen < 0 ? c.mean : c.halfMean[chosen];
}
