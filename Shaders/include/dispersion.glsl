// Dispersion of the views' colours at one tap (DESIGN §2), one sample at a time. `metric` is one of
// LF_METRIC_* (a specialisation constant in the scan, so the branches fold away); `weights` select the
// colour distance (colour_distance.glsl). Mirrors Source/Render/Dispersion.hpp; keep them in step.
#ifndef LF_DISPERSION_GLSL
#define LF_DISPERSION_GLSL

#include "colour_distance.glsl"

struct Dispersion {
    int count;
    vec3 mean;  // variance: running mean
    float m2;   // variance: sum of dist(x, mean before) · dist(x, mean after)
    vec3 low;   // element range: per-channel minimum; range: x = smallest distance from the origin
    vec3 high;  // element range: per-channel maximum; range: x = largest distance from the origin
    float sum;  // mean absolute difference: sum of the pairwise distances
};

vec3 gDispersionSamples[LF_MAX_VIEWS]; // mean absolute difference: the samples so far

Dispersion dispersionBegin() { return Dispersion(0, vec3(0.0), 0.0, vec3(3.4e38), vec3(-3.4e38), 0.0); }

void dispersionAdd(inout Dispersion s, vec3 x, int metric, vec3 weights) {
    s.count += 1;
    if (metric == LF_METRIC_VARIANCE) {
        vec3 before = s.mean;
        s.mean += (x - s.mean) / float(s.count);
        s.m2 += colourDistance(x - before, weights) * colourDistance(x - s.mean, weights);
    } else if (metric == LF_METRIC_RANGE) {
        float norm = colourDistance(x, weights);
        s.low.x = min(s.low.x, norm);
        s.high.x = max(s.high.x, norm);
    } else if (metric == LF_METRIC_ELEMENT_RANGE) {
        s.low = min(s.low, x);
        s.high = max(s.high, x);
    } else {
        for (int j = 0; j < s.count - 1; ++j) {
            s.sum += colourDistance(x - gDispersionSamples[j], weights);
        }
        gDispersionSamples[s.count - 1] = x;
    }
}

float dispersionValue(Dispersion s, int metric, vec3 weights) {
    if (s.count < 2) {
        return 0.0;
    }
    if (metric == LF_METRIC_VARIANCE) {
        return s.m2 / float(s.count - 1);
    }
    if (metric == LF_METRIC_RANGE) {
        return s.high.x - s.low.x;
    }
    if (metric == LF_METRIC_ELEMENT_RANGE) {
        return colourDistance(s.high - s.low, weights);
    }
    return s.sum / float(s.count * (s.count - 1) / 2);
}

// Welford variance with the Chebyshev distance on RGB: the automatic range's and the best single focus's
// block costs (block_cost.comp).
struct Welford {
    Dispersion d;
};

Welford welfordBegin() { return Welford(dispersionBegin()); }
void welfordAdd(inout Welford w, vec3 x) { dispersionAdd(w.d, x, LF_METRIC_VARIANCE, vec3(1.0)); }
float welfordVariance(Welford w) { return dispersionValue(w.d, LF_METRIC_VARIANCE, vec3(1.0)); }

#endif
