// Level-of-detail sampling of the views (ViewLevels.hpp), shared by the focus and composite passes. The
// includer declares `views` (level 0, RGBA8) and `coarseViews` (level 1, RGBA16F), defines
// LF_NODE_VIEW_LEVEL_BINDING (the first of three bindings for levels 2..4) and includes edges.glsl and
// node_ray.glsl first. With rays.viewLevels = 1 every sample is level 0's, exactly as without the chain.
#ifndef LF_NODE_VIEW_LEVELS_GLSL
#define LF_NODE_VIEW_LEVELS_GLSL

layout(set = 0, binding = LF_NODE_VIEW_LEVEL_BINDING + 0) uniform sampler2DArray viewLevel2;
layout(set = 0, binding = LF_NODE_VIEW_LEVEL_BINDING + 1) uniform sampler2DArray viewLevel3;
layout(set = 0, binding = LF_NODE_VIEW_LEVEL_BINDING + 2) uniform sampler2DArray viewLevel4;

// How fast the ray's plane-parallel offset grows with the pixel: for a point z metres behind the plane, one
// target pixel spans spread·|z + camera z| / z view px (every view has the same orientation and focal
// length, so the footprint is the same in all of them). Constant per pixel.
float viewLevelSpread(vec2 pixel) {
    Ray centre = rayThrough(pixel);
    Ray right = rayThrough(pixel + vec2(1.0, 0.0));
    Ray down = rayThrough(pixel + vec2(0.0, 1.0));
    vec2 slope = centre.direction.xy / centre.direction.z;
    vec2 dx = slope - right.direction.xy / right.direction.z;
    vec2 dy = slope - down.direction.xy / down.direction.z;
    return rays.focalLength * max(length(dx), length(dy));
}

// The level whose filter matches one target pixel at depth z. A level's texel is 2^l view px, but its
// filter (the [1 3 3 1] kernel per level, then bilinear sampling) spreads about twice as wide as a box over
// that texel, so level l serves footprints of 2^(l+1) px: level 0 up to 2 view px per target pixel
// (measured against a supersampled window: 43.3 dB with this choice, 34.5 dB one level blurrier, 37.2 dB
// with level 0 only; NodeViewLevelTests).
float viewLevelAt(float spread, float z) {
    if (rays.viewLevels <= 1) {
        return 0.0;
    }
    float footprint = spread * abs(z + rays.camera.z) / max(z, 1e-9);
    return clamp(log2(max(footprint, 1e-9)) - 1.0, 0.0, float(rays.viewLevels - 1));
}

// Level l's size: each level is half the one above, rounded up.
vec2 viewLevelSize(int level) {
    ivec2 size = ivec2(rays.viewSize);
    for (int l = 0; l < level; ++l) {
        size = (size + 1) / 2;
    }
    return vec2(size);
}

// View `layer` of level `level` at s (px of level 0): level l's texel j is centred on level 0's
// (j + ½)·2^l, so positions scale by 2^−l exactly.
vec3 sampleViewOfLevel(int level, float layer, vec2 s, int edges) {
    vec2 at = s * exp2(-float(level));
    vec2 size = viewLevelSize(level);
    if (level == 0) {
        return sampleView(views, layer, at, size, edges);
    } else if (level == 1) {
        return sampleView(coarseViews, layer, at, size, edges);
    } else if (level == 2) {
        return sampleView(viewLevel2, layer, at, size, edges);
    } else if (level == 3) {
        return sampleView(viewLevel3, layer, at, size, edges);
    }
    return sampleView(viewLevel4, layer, at, size, edges);
}

// Trilinear between the two levels around `level`.
vec3 sampleViewAtLevel(float level, float layer, vec2 s, int edges) {
    int lower = int(floor(level));
    float t = level - float(lower);
    vec3 colour = sampleViewOfLevel(lower, layer, s, edges);
    if (t > 0.0) {
        colour = mix(colour, sampleViewOfLevel(lower + 1, layer, s, edges), t);
    }
    return colour;
}

#endif
