// Occlusion-aware blending (docs/method.md "Synthesis"): at the focus map's disparity the four nearest views
// are blended with their bilinear weights, and a view that sees something else there (an occluder in front of
// the point the others see) would ghost into the result. Each view's weight is multiplied by its agreement
// exp(-(d / sigma)²) with the consensus colour, d the Chebyshev distance of its sample from it. The
// consensus is found by iteratively reweighted means (the bilinear mean, then twice the mean reweighted by
// the agreement with the previous one), so an outvoted view loses its weight; every step is continuous in
// the samples, so a tiny difference between two samplers never flips a choice. Shared GLSL/C++
// (lf_shared.h) by synthesis.comp, the node's composite and CpuRenderer::synthesise; include after
// lf_shared.h and colour_distance.h.
#ifndef LF_VIEW_BLEND_H
#define LF_VIEW_BLEND_H

#define LF_BLEND_ITERATIONS 2

#ifdef __cplusplus
namespace lf::shader {
#endif

// exp(-(d / sigma)²) of each sample's distance from `consensus`.
LF_INLINE vec4 agreementWith(vec3 consensus, vec3 x0, vec3 x1, vec3 x2, vec3 x3, float sigma) {
    vec4 d = vec4(colourDistance(x0 - consensus, vec3(1.0f)), colourDistance(x1 - consensus, vec3(1.0f)),
                  colourDistance(x2 - consensus, vec3(1.0f)), colourDistance(x3 - consensus, vec3(1.0f))) /
             sigma;
    return vec4(exp(-d.x * d.x), exp(-d.y * d.y), exp(-d.z * d.z), exp(-d.w * d.w));
}

// The mean of x0..x3 weighted by w, or `fallback` where the weights vanish.
LF_INLINE vec3 weightedMean(vec3 x0, vec3 x1, vec3 x2, vec3 x3, vec4 w, vec3 fallback) {
    float total = w.x + w.y + w.z + w.w;
    return total > 0.0f ? (w.x * x0 + w.y * x1 + w.z * x2 + w.w * x3) / total : fallback;
}

// The factors (each in (0, 1], 0 for a view not kept) that multiply the bilinear weights `weights` of the
// kept samples x0..x3 (keep: 1 or 0 each). sigma <= 0: keep itself (plain bilinear blending).
LF_INLINE vec4 agreementWeights(vec3 x0, vec3 x1, vec3 x2, vec3 x3, vec4 weights, vec4 keep, float sigma) {
    if (!(sigma > 0.0f)) {
        return keep;
    }
    vec4 w = weights * keep;
    vec3 consensus = weightedMean(x0, x1, x2, x3, w, weightedMean(x0, x1, x2, x3, keep, x0));
    for (int i = 0; i < LF_BLEND_ITERATIONS; ++i) {
        consensus =
            weightedMean(x0, x1, x2, x3, w * agreementWith(consensus, x0, x1, x2, x3, sigma), consensus);
    }
    return keep * agreementWith(consensus, x0, x1, x2, x3, sigma);
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
