// Dispersion of the views' colours at one tap (DESIGN §2, docs/method.md "Dispersion metrics"), one sample
// at a time. `metric` is one of LF_METRIC_* (a specialisation constant in the scan, so the branches fold
// away); `weights` select the colour distance (colour_distance.h and welford.h, included before this).
// Hosted (lf_shared.h): the mean absolute difference keeps the samples in a per-invocation array, one
// region (`slot`) per set measured at once (occlusion-aware dispersion measures five). No include guard:
// C++ includes it in more than one host class.

#define LF_DISPERSION_SLOTS 5

struct Dispersion {
    int slot; // the region of gDispersionSamples this set's samples go to (mean absolute difference)
    int count;
    Welford variance; // variance (welford.h)
    vec3 low;         // element range: per-channel minimum; range: x = smallest distance from the origin
    vec3 high;        // element range: per-channel maximum; range: x = largest distance from the origin
    float sum;        // mean absolute difference: sum of the pairwise distances
};

vec3 gDispersionSamples[LF_DISPERSION_SLOTS * LF_MAX_VIEWS]; // mean absolute difference: the samples so far

Dispersion dispersionBegin(int slot) {
    Dispersion s;
    s.slot = slot * LF_MAX_VIEWS;
    s.count = 0;
    s.variance = welfordBegin();
    s.low = vec3(LF_HUGE);
    s.high = vec3(-LF_HUGE);
    s.sum = 0.0f;
    return s;
}

void dispersionAdd(LF_INOUT(Dispersion) s, vec3 x, int metric, vec3 weights) {
    s.count += 1;
    if (metric == LF_METRIC_VARIANCE) {
        welfordAdd(s.variance, x, weights);
    } else if (metric == LF_METRIC_RANGE) { // spread of the distances from the origin
        float norm = colourDistance(x, weights);
        s.low.x = min(s.low.x, norm);
        s.high.x = max(s.high.x, norm);
    } else if (metric == LF_METRIC_ELEMENT_RANGE) {
        s.low = min(s.low, x);
        s.high = max(s.high, x);
    } else {
        for (int j = 0; j < s.count - 1; ++j) {
            s.sum += colourDistance(x - gDispersionSamples[s.slot + j], weights);
        }
        gDispersionSamples[s.slot + s.count - 1] = x;
    }
}

float dispersionValue(Dispersion s, int metric, vec3 weights) {
    if (s.count < 2) {
        return 0.0f;
    }
    if (metric == LF_METRIC_VARIANCE) {
        return welfordValue(s.variance);
    }
    if (metric == LF_METRIC_RANGE) {
        return s.high.x - s.low.x;
    }
    if (metric == LF_METRIC_ELEMENT_RANGE) {
        return colourDistance(s.high - s.low, weights);
    }
    return s.sum / float(s.count * (s.count - 1) / 2);
}
