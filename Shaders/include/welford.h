// Welford's one-pass variance of a colour distance (thesis Alg. 6, as a true variance):
// mean' = mean + (x − mean)/i, m2 += dist(x − mean)·dist(x − mean'), value m2/(n − 1). Shared GLSL/C++
// (lf_shared.h); include after lf_shared.h and colour_distance.h. dispersion.h's variance and the blending's
// consensus (view_blend.h) use it.
#ifndef LF_WELFORD_H
#define LF_WELFORD_H

#ifdef __cplusplus
namespace lf::shader {
#endif

struct Welford {
    int count;
    vec3 mean;
    float m2;
};

LF_INLINE Welford welfordBegin() {
    Welford w;
    w.count = 0;
    w.mean = vec3(0.0f);
    w.m2 = 0.0f;
    return w;
}

LF_INLINE void welfordAdd(LF_INOUT(Welford) w, vec3 x, vec3 weights) {
    w.count += 1;
    vec3 before = w.mean;
    w.mean += (x - w.mean) / float(w.count);
    w.m2 += colourDistance(x - before, weights) * colourDistance(x - w.mean, weights);
}

// 0 for fewer than two samples.
LF_INLINE float welfordValue(Welford w) {
    return w.count < 2 ? 0.0f : w.m2 / float(w.count - 1);
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
