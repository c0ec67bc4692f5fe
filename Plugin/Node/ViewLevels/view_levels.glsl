// Level-of-detail sampling of the views (ViewLevels.hpp), shared by the focus and composite passes: which
// mip level of the view array matches a target pixel. The includer samples that level with edges.glsl's
// sampleViewAtLod (one texture read: a branch per level would cost a read per level on lavapipe, which runs
// both sides of every branch). Include after node_ray.glsl. With rays.viewLevels = 1 every sample is level
// 0's, exactly as without the chain.
#ifndef LF_NODE_VIEW_LEVELS_GLSL
#define LF_NODE_VIEW_LEVELS_GLSL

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
    return clamp(log2(max(footprint, 1e-9)) - 1.0 + rays.levelBias, 0.0, float(rays.viewLevels - 1));
}

// The live scan's hypotheses over a texel's interval where its samples are at level l or coarser
// (NodeSettings::levelSpacing): at level l a disparity error of 2^l view px moves a sample by about one of the
// level's texels, what one base step moves it at level 0, so hypotheses 2^l base steps apart tell apart what
// the level shows and no more (sub-step refinement still places the choice between them). l is the level at
// the interval's far end, the finest (the footprint shrinks with depth), rounded down. Where the ray meets the
// plane `span` grid steps outside the grid the views' colours are extrapolated that far and an error is
// multiplied by it (node_focus.comp, gScanSpan): the stride is divided by it. At least 3 (the sub-step
// parabola's neighbours), at most n.
int hypothesesAtLevel(int n, float spread, vec2 interval, float span) {
    int level = int(floor(viewLevelAt(spread, depthOfDisparity(interval.x)) - log2(max(span, 1.0))));
    int stride = 1 << clamp(level, 0, 8);
    return clamp((n - 1 + stride - 1) / stride + 1, min(n, 3), n);
}

#endif
