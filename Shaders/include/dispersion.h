// Dispersion of the views' colours at one tap (DESIGN §2, docs/method.md "Dispersion metrics"), one sample
// at a time. `metric` is one of LF_METRIC_* (a specialisation constant in the scan, so the branches fold
// away); `weights` select the colour distance (colour_distance.h, included before this).
// Hosted (lf_shared.h): the mean absolute difference keeps the samples in a per-invocation array. No include
// guard: C++ includes it in more than one host class.

struct Dispersion {
    int count;
    vec3 mean; // variance: running mean
    float m2;  // variance: sum of dist(x, mean before) · dist(x, mean after)
    vec3 low;  // element range: per-channel minimum; range: x = smallest distance from the origin
    vec3 high; // element range: per-channel maximum; range: x = largest distance from the origin
    float sum; // mean absolute difference: sum of the pairwise distances
};

vec3 gDispersionSamples[LF_MAX_VIEWS]; // mean absolute difference: the samples so far

Dispersion dispersionBegin() {
    Dispersion s;
    s.count = 0;
    s.mean = vec3(0.0f);
    s.m2 = 0.0f;
    s.low = vec3(LF_HUGE);
    s.high = vec3(-LF_HUGE);
    s.sum = 0.0f;
    return s;
}

void dispersionAdd(LF_INOUT(Dispersion) s, vec3 x, int metric, vec3 weights) {
    s.count += 1;
    if (metric == LF_METRIC_VARIANCE) { // Welford (thesis Alg. 6, a true variance)
        vec3 before = s.mean;
        s.mean += (x - s.mean) / float(s.count);
        s.m2 += colourDistance(x - before, weights) * colourDistance(x - s.mean, weights);
    } else if (metric == LF_METRIC_RANGE) { // spread of the distances from the origin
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
        return 0.0f;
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
