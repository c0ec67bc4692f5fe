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

// Catmull-Rom cubic resampling (docs/method.md "Synthesis"): the weights of texels i0 - 1 .. i0 + 2 for a
// position a fraction t past texel i0's centre. They sum to 1, give texel i0 itself at t = 0 and, unlike the
// linear filter, do not low-pass a view read half-way between its texels.
LF_INLINE vec4 catmullRomWeights(float t) {
    float t2 = t * t;
    float t3 = t2 * t;
    return vec4(0.5f * (-t3 + 2.0f * t2 - t), 0.5f * (3.0f * t3 - 5.0f * t2 + 2.0f),
                0.5f * (-3.0f * t3 + 4.0f * t2 + t), 0.5f * (t3 - t2));
}

// The texel index i of a row of n texels that the cubic footprint reads with out-of-image sampling `edges`
// (the mirror mode reflects the position first, like the linear filter): the alternate addressing, else the
// edge texel.
LF_INLINE int cubicTexelIndex(int i, int n, int edges) {
    return edges == LF_EDGE_ALTERNATE ? alternateIndex(i, n) : clamp(i, 0, n - 1);
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
