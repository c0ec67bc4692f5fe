// Welford's one-pass variance with the Chebyshev colour distance (thesis Alg. 6 as a true variance).
// Mirrors Source/Render/CpuSampling.hpp (WelfordChebyshev); keep them in step.
#ifndef LF_DISPERSION_GLSL
#define LF_DISPERSION_GLSL

float chebyshev(vec3 a, vec3 b) {
    vec3 d = abs(a - b);
    return max(d.x, max(d.y, d.z));
}

struct Welford {
    float count;
    vec3 mean;
    float m2;
};

Welford welfordBegin() { return Welford(0.0, vec3(0.0), 0.0); }

void welfordAdd(inout Welford w, vec3 x) {
    w.count += 1.0;
    vec3 before = w.mean;
    w.mean += (x - w.mean) / w.count;
    w.m2 += chebyshev(x, before) * chebyshev(x, w.mean);
}

float welfordVariance(Welford w) { return w.count > 1.0 ? w.m2 / (w.count - 1.0) : 0.0; }

#endif
