// Sampling a view at a position that may lie outside it (DESIGN §2), in pixel units of the sampled level
// (pixel i covers [i, i + 1)). `edges` is one of LF_EDGE_*:
// - clamp: the edge texel (the sampler's CLAMP_TO_EDGE);
// - mirror: the position reflected at the image border (period 2·size), then clamp-to-edge filtering;
//   the same as MIRRORED_REPEAT addressing of each texel of the bilinear footprint;
// - blend: sampled like clamp; the caller drops out-of-image samples (insideImage) and renormalises;
// - alternate: a texel index o texels beyond the edge reads the edge texel for even o and its inner
//   neighbour for odd o, so shifted borders do not repeat one colour into identical streaks.
// The addressing is edge_addressing.h, shared with the CPU sampler (Render/CpuSampling.hpp).
#ifndef LF_EDGES_GLSL
#define LF_EDGES_GLSL

#include "edge_addressing.h"

// As sampleView, at mip level `lod` of an image with mips (fractional: between two levels); s and size are in
// level 0's px. Alternate addressing reads the nearest level's texels. Level l's texel j is centred on level
// 0's (j + ½)·2^l where the size halves exactly (Vulkan rounds each level's size down).
vec3 sampleViewAtLod(sampler2DArray image, float layer, vec2 s, vec2 size, float lod, int edges) {
    if (edges == LF_EDGE_MIRROR) {
        s = vec2(mirrorCoordinate(s.x, size.x), mirrorCoordinate(s.y, size.y));
    } else if (edges == LF_EDGE_ALTERNATE) {
        int level = int(lod + 0.5);
        vec2 levelSize = level == 0 ? size : vec2(textureSize(image, level).xy);
        vec2 f = s * (levelSize / size) - 0.5;
        vec2 base = floor(f);
        ivec2 i0 = ivec2(base);
        ivec2 n = ivec2(levelSize);
        if (any(lessThan(i0, ivec2(0))) || any(greaterThan(i0 + 1, n - 1))) {
            vec2 a = f - base;
            int x0 = alternateIndex(i0.x, n.x);
            int x1 = alternateIndex(i0.x + 1, n.x);
            int y0 = alternateIndex(i0.y, n.y);
            int y1 = alternateIndex(i0.y + 1, n.y);
            int l = int(layer);
            vec3 top = mix(texelFetch(image, ivec3(x0, y0, l), level).rgb,
                           texelFetch(image, ivec3(x1, y0, l), level).rgb, a.x);
            vec3 bottom = mix(texelFetch(image, ivec3(x0, y1, l), level).rgb,
                              texelFetch(image, ivec3(x1, y1, l), level).rgb, a.x);
            return mix(top, bottom, a.y);
        }
    }
    return textureLod(image, vec3(s / size, layer), lod).rgb;
}

vec3 sampleView(sampler2DArray image, float layer, vec2 s, vec2 size, int edges) {
    return sampleViewAtLod(image, layer, s, size, 0.0, edges);
}

// Catmull-Rom cubic sample (catmullRomWeights): 16 texel fetches, addressed by cubicTexelIndex.
vec3 sampleViewCubic(sampler2DArray image, float layer, vec2 s, vec2 size, int edges) {
    if (edges == LF_EDGE_MIRROR) {
        s = vec2(mirrorCoordinate(s.x, size.x), mirrorCoordinate(s.y, size.y));
    }
    vec2 f = s - 0.5;
    vec2 base = floor(f);
    vec4 wx = catmullRomWeights(f.x - base.x);
    vec4 wy = catmullRomWeights(f.y - base.y);
    ivec2 i0 = ivec2(base);
    ivec2 n = ivec2(size);
    int l = int(layer);
    vec3 sum = vec3(0.0);
    for (int j = 0; j < 4; ++j) {
        int y = cubicTexelIndex(i0.y - 1 + j, n.y, edges);
        vec3 row = vec3(0.0);
        for (int i = 0; i < 4; ++i) {
            row += wx[i] * texelFetch(image, ivec3(cubicTexelIndex(i0.x - 1 + i, n.x, edges), y, l), 0).rgb;
        }
        sum += wy[j] * row;
    }
    return sum;
}

// The view at s read as synthesis reads it: `resampling` is LF_RESAMPLING_*.
vec3 resampleView(sampler2DArray image, float layer, vec2 s, vec2 size, int edges, int resampling) {
    return resampling == LF_RESAMPLING_CUBIC ? sampleViewCubic(image, layer, s, size, edges)
                                             : sampleView(image, layer, s, size, edges);
}

#endif
