// Colour distance of a per-channel difference: max over channels of weight_c · |delta_c| (DESIGN §2).
// Chebyshev on RGB or YUV: weights (1, 1, 1); Y only: (1, 0, 0); weighted YUV: (w, 1, 1). The views are
// already in the distance's colour space (converted once: view_prepare.comp, CpuSampling toYuv). Shared
// GLSL/C++ (lf_shared.h); include after lf_shared.h.
#ifndef LF_COLOUR_DISTANCE_H
#define LF_COLOUR_DISTANCE_H

#ifdef __cplusplus
namespace lf::shader {
#endif

LF_INLINE float colourDistance(vec3 delta, vec3 weights) {
    vec3 a = weights * abs(delta);
    return max(a.x, max(a.y, a.z));
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
