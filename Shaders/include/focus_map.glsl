// Reading the focus map at an output pixel, shared by synthesis.comp and depth_of_field.comp. Expects
// `focusMap` (r32f image) declared before inclusion. A map of the output's size is read with one load
// (a bilinear read at a texel centre is that texel); a smaller map is read bilinearly by hand, 4 loads
// (R32F linear filtering is optional in Vulkan). Mirrors sampleMap in Render/CpuSampling.hpp.
#ifndef LF_FOCUS_MAP_GLSL
#define LF_FOCUS_MAP_GLSL

float focusAt(ivec2 pixel, ivec2 outputSize, ivec2 mapSize) {
    if (mapSize == outputSize) {
        return imageLoad(focusMap, pixel).r;
    }
    vec2 position = (vec2(pixel) + 0.5) * vec2(mapSize) / vec2(outputSize);
    vec2 f = position - 0.5;
    vec2 base = floor(f);
    vec2 a = f - base;
    ivec2 i0 = clamp(ivec2(base), ivec2(0), mapSize - 1);
    ivec2 i1 = clamp(ivec2(base) + 1, ivec2(0), mapSize - 1);
    float top = mix(imageLoad(focusMap, i0).r, imageLoad(focusMap, ivec2(i1.x, i0.y)).r, a.x);
    float bottom = mix(imageLoad(focusMap, ivec2(i0.x, i1.y)).r, imageLoad(focusMap, i1).r, a.x);
    return mix(top, bottom, a.y);
}

#endif
