// Where a sample outside its view reads (DESIGN §2, docs/method.md "Out-of-image sampling"), in px of the
// sampled level (pixel i covers [i, i + 1)). Shared GLSL/C++ (lf_shared.h); include after lf_shared.h. The
// sampling itself is each side's: edges.glsl (textures) and Render/CpuSampling.hpp.
#ifndef LF_EDGE_ADDRESSING_H
#define LF_EDGE_ADDRESSING_H

#ifdef __cplusplus
namespace lf::shader {
#endif

// Whether s lies on the image [0, size.x] x [0, size.y] (blend edges drop the samples that do not).
LF_INLINE bool insideImage(vec2 s, vec2 size) {
    return all(greaterThanEqual(s, vec2(0.0f))) && all(lessThanEqual(s, size));
}

// Mirror edges: u reflected at the border with period 2·size (MIRRORED_REPEAT of each footprint texel).
LF_INLINE float mirrorCoordinate(float u, float size) {
    float period = 2.0f * size;
    float t = u - period * floor(u / period);
    return t > size ? period - t : t;
}

// Alternate edges: texel index i of a row of n texels; o texels beyond the edge reads the edge texel for
// even o and its inner neighbour for odd o (..., e, n, e, n | e, n, ...).
LF_INLINE int alternateIndex(int i, int n) {
    if (i < 0) {
        return ((-i) & 1) == 1 ? min(1, n - 1) : 0;
    }
    if (i > n - 1) {
        return ((i - (n - 1)) & 1) == 1 ? max(n - 2, 0) : n - 1;
    }
    return i;
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
