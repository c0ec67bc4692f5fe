#version 450
// One separable pass of the depth-of-field blur (thesis Alg. 5) along pc.axis; the formula is in
// Render/DepthOfFieldBlur.hpp, which is the CPU reference. The half-pixel taps are read as two texel
// loads (the colour is an rgba32f storage image), which is what a bilinear fetch at that offset returns.
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0, r32f) uniform readonly image2D focusMap;
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D source;
layout(set = 0, binding = 2, rgba32f) uniform writeonly image2D destination;
layout(push_constant) uniform Push { DepthOfFieldPush pc; };

#include "focus_map.glsl"

vec3 at(ivec2 pixel, int step) {
    return imageLoad(source, clamp(pixel + step * pc.axis, ivec2(0), pc.outputSize - 1)).rgb;
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, pc.outputSize))) {
        return;
    }
    float d = focusAt(pixel, pc.outputSize, pc.mapSize);
    float defocus = max(0.0, abs(d - pc.focus) - pc.range);
    int taps = min(pc.maxTaps, int(floor(defocus * pc.tapsPerDefocus + 0.5)));
    vec4 centre = imageLoad(source, pixel);
    vec3 sum = float(taps + 1) * centre.rgb;
    for (int i = 0; i < taps; ++i) {
        vec3 forward = 0.5 * (at(pixel, 2 * i + 1) + at(pixel, 2 * i + 2));
        vec3 backward = 0.5 * (at(pixel, -2 * i - 1) + at(pixel, -2 * i - 2));
        sum += float(taps - i) * (forward + backward);
    }
    imageStore(destination, pixel, vec4(sum / float((taps + 1) * (taps + 1)), centre.a));
}
