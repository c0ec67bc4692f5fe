// The colour-guided weighted median of the focus map (docs/method.md "Focus-map filters"): each texel takes
// the weighted median of the map over its 5 x 5 window, each neighbour weighted by how closely its guide
// colour (the colour the views agree on at the scanned focus) matches the centre's, exp(-d / sigma) with d
// the Chebyshev distance of the two guide colours. So depth edges follow colour edges: the values of the
// texel's own surface outweigh those across an edge, which a plain median of nine would mix in. Shared
// GLSL/C++ (lf_shared.h): weighted_median.comp and Render/MapFilters.cpp sum the same weights in the same
// order.
#ifndef LF_WEIGHTED_MEDIAN_H
#define LF_WEIGHTED_MEDIAN_H

#define LF_WEIGHTED_MEDIAN_RADIUS 2
#define LF_WEIGHTED_MEDIAN_TAPS 25

#ifdef __cplusplus
namespace lf::shader {
#endif

LF_INLINE float guideWeight(vec3 centre, vec3 other, float sigma) {
    return exp(-colourDistance(other - centre, vec3(1.0f)) / sigma);
}

// The smallest of the n values whose weight, with every value not above it, reaches half the total.
LF_INLINE float weightedMedian(float values[LF_WEIGHTED_MEDIAN_TAPS], float weights[LF_WEIGHTED_MEDIAN_TAPS],
                               int n) {
    float total = 0.0f;
    for (int i = 0; i < n; ++i) {
        total += weights[i];
    }
    float best = LF_HUGE;
    for (int i = 0; i < n; ++i) {
        float atOrBelow = 0.0f;
        for (int j = 0; j < n; ++j) {
            atOrBelow += values[j] <= values[i] ? weights[j] : 0.0f;
        }
        if (2.0f * atOrBelow >= total && values[i] < best) {
            best = values[i];
        }
    }
    return best;
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
