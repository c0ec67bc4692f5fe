// Occlusion-aware blending (docs/method.md "Synthesis"): at the focus map's disparity the four nearest views
// are blended with their bilinear weights, and a view that sees something else there (an occluder in front of
// the point the others see) would ghost into the result. Each view's weight is multiplied by its agreement
// exp(-(d / sigma)²) with the consensus colour, d the Chebyshev distance of its sample from it. The
// consensus is the weighted mean of all kept views, or of the pair on one side of the novel position (left
// TL+BL, right TR+BR, top TL+TR, bottom BL+BR) whose views agree best, where that pair's dispersion times the
// penalty is below all the views' — the choice the scan makes for occlusion-aware dispersion. Shared
// GLSL/C++ (lf_shared.h) by synthesis.comp, the node's composite and CpuRenderer::synthesise; include after
// lf_shared.h, colour_distance.h and welford.h.
#ifndef LF_VIEW_BLEND_H
#define LF_VIEW_BLEND_H

#ifdef __cplusplus
namespace lf::shader {
#endif

// Welford variance of the kept samples among a, b, c, e (keep: 1 or 0 each), in that order.
LF_INLINE float keptVariance(vec3 a, vec3 b, vec3 c, vec3 e, vec4 keep) {
    Welford w = welfordBegin();
    if (keep.x > 0.0f) {
        welfordAdd(w, a, vec3(1.0f));
    }
    if (keep.y > 0.0f) {
        welfordAdd(w, b, vec3(1.0f));
    }
    if (keep.z > 0.0f) {
        welfordAdd(w, c, vec3(1.0f));
    }
    if (keep.w > 0.0f) {
        welfordAdd(w, e, vec3(1.0f));
    }
    return welfordValue(w);
}

// The factors (each in (0, 1], 0 for a view not kept) that multiply the bilinear weights `weights` of the
// kept samples x0..x3 (corners TL, TR, BL, BR; keep 1 or 0 each). sigma <= 0: keep itself.
LF_INLINE vec4 agreementWeights(vec3 x0, vec3 x1, vec3 x2, vec3 x3, vec4 weights, vec4 keep, float sigma,
                                float penalty) {
    if (!(sigma > 0.0f)) {
        return keep;
    }
    vec4 w = weights * keep;
    float best = keptVariance(x0, x1, x2, x3, keep);
    vec4 chosen = keep; // all kept views
    // The pairs: left (0, 2), right (1, 3), top (0, 1), bottom (2, 3).
    vec4 pairs[4];
    pairs[0] = vec4(1.0f, 0.0f, 1.0f, 0.0f);
    pairs[1] = vec4(0.0f, 1.0f, 0.0f, 1.0f);
    pairs[2] = vec4(1.0f, 1.0f, 0.0f, 0.0f);
    pairs[3] = vec4(0.0f, 0.0f, 1.0f, 1.0f);
    for (int p = 0; p < 4; ++p) {
        vec4 members = pairs[p] * keep;
        if (members.x + members.y + members.z + members.w < 2.0f) {
            continue;
        }
        float value = penalty * keptVariance(x0, x1, x2, x3, members);
        if (value < best) {
            best = value;
            chosen = members;
        }
    }
    vec4 cw = w * chosen;
    float total = cw.x + cw.y + cw.z + cw.w;
    if (!(total > 0.0f)) {
        cw = chosen;
        total = chosen.x + chosen.y + chosen.z + chosen.w;
    }
    vec3 consensus = (cw.x * x0 + cw.y * x1 + cw.z * x2 + cw.w * x3) / total;
    vec4 d = vec4(colourDistance(x0 - consensus, vec3(1.0f)), colourDistance(x1 - consensus, vec3(1.0f)),
                  colourDistance(x2 - consensus, vec3(1.0f)), colourDistance(x3 - consensus, vec3(1.0f))) /
             sigma;
    return keep * vec4(exp(-d.x * d.x), exp(-d.y * d.y), exp(-d.z * d.z), exp(-d.w * d.w));
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
