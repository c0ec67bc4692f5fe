// The colour history (issue 12; ColourHistory.hpp, docs/node.md "Colour history"), included by the composite's
// fragment shader in its history variants (LF_NODE_WITH_HISTORY). The point the pixel shows, projected with the
// previous frame's assetToClip (camera and instance motion: the point is in asset space), gives where the
// previous frame showed it; its colour there is blended into this frame's, TAA-style, where
//   - the previous frame showed the same surface there (its stored view depth agrees with the point's, per
//     tap: a disocclusion or another instance is not blended in), and
//   - clamped to the box of the colours the four views offer for this point (widened by clampMargin): where
//     the views agree the blend is already right and the history cannot drag it away (no ghosting); where
//     they disagree (an occlusion, a focus between surfaces) the blend changes with the camera's position in
//     the grid, and the history steadies it.
// Every covered fragment writes what it shows into this frame's history (a fragment the host's geometry hides
// too: the next frame may see it), so the next frame reads it.
#include "colour_history.h"

layout(set = 0, binding = 9) uniform sampler2D previousHistory;
layout(set = 0, binding = 10, LF_NODE_HISTORY_FORMAT_GLSL) uniform writeonly image2D currentHistory;
layout(set = 0, binding = 11, std430) readonly buffer HistoryBlock { HistoryParams history; };

// Catmull-Rom weights of the four taps around a sample at fraction t past the second one.
vec4 catmullRom(float t) {
    return vec4(t * (-0.5 + t * (1.0 - 0.5 * t)), 1.0 + t * t * (-2.5 + 1.5 * t), t * (0.5 + t * (2.0 - 1.5 * t)),
                t * t * (-0.5 + 0.5 * t));
}

// The previous frame's colour of the point `p` (asset space), or a negative weight where it has none.
// Catmull-Rom over 4 x 4 taps, not bilinear: the history is resampled every frame, and bilinear resampling at a
// moving sub-pixel offset blurs it a little more each frame (at 128², the brick wall's mortar on the window's
// sweep). Each tap counts only where it shows the same surface (its stored view depth
// agrees with the point's); the bilinear footprint of those taps must be at least half the sample's.
vec4 previousColourOf(vec3 p) {
    vec4 clip = history.previousAssetToClip * vec4(p, 1.0);
    if (clip.w <= 0.0) {
        return vec4(0.0, 0.0, 0.0, -1.0); // behind the previous camera
    }
    vec2 ndc = clip.xy / clip.w;
    vec2 at = (ndc * 0.5 + 0.5) * history.previousViewportSize - 0.5; // texel centres at integers
    vec2 base = floor(at);
    vec2 f = at - base;
    vec4 wx = catmullRom(f.x);
    vec4 wy = catmullRom(f.y);
    ivec2 size = textureSize(previousHistory, 0);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    float footprint = 0.0; // bilinear weight of the four nearest taps that show the surface
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            ivec2 tap = ivec2(base) + ivec2(i - 1, j - 1);
            if (any(lessThan(tap, ivec2(0))) || any(greaterThanEqual(tap, size))) {
                continue;
            }
            vec4 texel = texelFetch(previousHistory, tap, 0);
            if (!(texel.a > 0.0 && abs(texel.a - clip.w) <= history.depthTolerance * clip.w)) {
                continue;
            }
            float w = wx[i] * wy[j];
            sum += w * texel.rgb;
            weight += w;
            if ((i == 1 || i == 2) && (j == 1 || j == 2)) {
                footprint += (i == 1 ? 1.0 - f.x : f.x) * (j == 1 ? 1.0 - f.y : f.y);
            }
        }
    }
    return footprint >= 0.5 && weight > 0.25 ? vec4(sum / weight, footprint) : vec4(0.0, 0.0, 0.0, -1.0);
}

// What the pixel shows: the current blend `current` of the point `p`, steadied by the history; the views'
// colours for the point are `x[i]` where `weights[i] > 0`. Also writes it into this frame's history.
vec3 resolveColourHistory(vec2 pixel, vec3 p, vec3 current, vec3 x[4], vec4 weights) {
    vec3 shown = current;
    if (history.valid != 0) {
        vec4 previous = previousColourOf(p);
        if (previous.a > 0.0) {
            vec3 lo = current;
            vec3 hi = current;
            for (int i = 0; i < 4; ++i) {
                if (weights[i] > 0.0) {
                    lo = min(lo, x[i]);
                    hi = max(hi, x[i]);
                }
            }
            vec3 clamped = clamp(previous.rgb, lo - history.clampMargin, hi + history.clampMargin);
            shown = mix(clamped, current, history.currentWeight);
        }
    }
    vec4 clip = rays.assetToClip * vec4(p, 1.0);
    imageStore(currentHistory, ivec2(pixel - history.viewportOrigin), vec4(shown, max(clip.w, 0.0)));
    return shown;
}
