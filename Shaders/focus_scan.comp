#version 450
// Per-pixel focus scan (thesis Alg. 1): for each focus-map texel, every hypothesis, the dispersion of the
// views' colours at the shifted positions (optionally a pinwheel block of taps), then the robust argmin.
// One thread per texel loops over hypotheses: no assumption on subgroup size. The curve is reduced while
// it is computed (cost_curve.glsl). Mirrors CpuRenderer::focusScan.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, std140) uniform ViewSetBlock { ViewSet viewSet; };
layout(set = 0, binding = 2, r32f) uniform writeonly image2D focusMap;
layout(push_constant) uniform Push { FocusScanPush pc; };

#include "cost_curve.glsl"
#include "dispersion.glsl"

const vec2 kTaps[5] = vec2[5](vec2(0.0, 0.0), vec2(-1.0, 0.5), vec2(0.5, 1.0), vec2(1.0, -0.5), vec2(-0.5, -1.0));

float hypothesis(int k) { return pc.rangeMin + (pc.rangeMax - pc.rangeMin) * float(k) / float(pc.hypotheses - 1); }

void main() {
    ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(texel, pc.mapSize))) {
        return;
    }
    vec2 nativeSize = vec2(textureSize(views, 0).xy);
    vec2 centre = (vec2(texel) + 0.5) * pc.mapToNative;

    bool saddle = (pc.flags & LF_FLAG_SADDLE) != 0u;
    bool border = (pc.flags & LF_FLAG_BORDER) != 0u;
    CurveChoice curve = curveBegin();
    for (int k = 0; k < pc.hypotheses; ++k) {
        float d = hypothesis(k);
        float cost = 0.0;
        for (int t = 0; t < pc.tapCount; ++t) {
            vec2 p = centre + kTaps[t] * pc.radius;
            Welford w = welfordBegin();
            for (int v = 0; v < pc.viewCount; ++v) {
                vec4 view = viewSet.views[v];
                vec2 s = p - d * view.yz;
                welfordAdd(w, textureLod(views, vec3(s / nativeSize, view.x), 0.0).rgb);
            }
            cost += welfordVariance(w);
        }
        curveAdd(curve, cost / float(pc.tapCount), pc.hypotheses, saddle, pc.saddleSensitivity, pc.borderCheckCount,
                 pc.borderTolerance);
    }
    int best = curveFinish(curve, pc.hypotheses, border, pc.borderCheckCount, pc.borderThreshold, pc.borderTolerance);
    imageStore(focusMap, texel, vec4(hypothesis(best)));
}
