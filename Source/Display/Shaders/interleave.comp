#version 450
// The lenticular interleave (thesis Eq. 4.3, DESIGN §7): each subpixel of the panel shows the view
//   floor(frac((x + h·s + y·t)·p − c) · N)
// sampled at the pixel's position inside that view's tile (letterboxed, shifted by the view's zero-parallax
// shift). Display/Interleave.hpp documents it and Display/Interleave.cpp is the CPU reference; every step is
// `precise` and in the same order so both round alike. Texels are handled as whole numbers 0..255 (rounded
// back from the UNORM fetch) and the result is rounded once, so the output is exact, not driver-rounded.
#extension GL_GOOGLE_include_directive : require
#include "display_shared.h"

layout(local_size_x = LF_DISPLAY_GROUP, local_size_y = LF_DISPLAY_GROUP) in;

layout(set = 0, binding = 0, rgba8) uniform readonly image2D quilt;
layout(set = 0, binding = 1, rgba8) uniform writeonly image2D panel;
layout(set = 0, binding = 2) readonly buffer Shifts { float viewShift[]; };
layout(push_constant) uniform Push { InterleavePush pc; };

float texel(ivec2 origin, int x, int y, int channel) {
    return round(imageLoad(quilt, origin + ivec2(x, y))[channel] * 255.0);
}

// Channel `channel` of view `view` at view coordinates (u, v), v upward; 0 outside the letterboxed frame.
float sampleView(int view, float u, float v, int channel) {
    if (u < 0.0 || u >= 1.0 || v < 0.0 || v >= 1.0) {
        return 0.0;
    }
    ivec2 origin = ivec2((view % pc.columns) * pc.tileSize.x, pc.quiltSize.y - (view / pc.columns + 1) * pc.tileSize.y);
    precise float tx = u * float(pc.tileSize.x) - 0.5 - viewShift[view];
    precise float ty = (1.0 - v) * float(pc.tileSize.y) - 0.5;
    float x0 = floor(tx);
    float y0 = floor(ty);
    precise float fx = tx - x0;
    precise float fy = ty - y0;
    int ix0 = clamp(int(x0), 0, pc.tileSize.x - 1);
    int ix1 = clamp(int(x0) + 1, 0, pc.tileSize.x - 1);
    int iy0 = clamp(int(y0), 0, pc.tileSize.y - 1);
    int iy1 = clamp(int(y0) + 1, 0, pc.tileSize.y - 1);
    precise float top = texel(origin, ix0, iy0, channel) * (1.0 - fx) + texel(origin, ix1, iy0, channel) * fx;
    precise float bottom = texel(origin, ix0, iy1, channel) * (1.0 - fx) + texel(origin, ix1, iy1, channel) * fx;
    precise float value = top * (1.0 - fy) + bottom * fy;
    return clamp(floor(value + 0.5), 0.0, 255.0);
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, pc.screenSize))) {
        return;
    }
    precise float x = (float(pixel.x) + 0.5) * pc.invScreen.x;
    precise float y = (float(pc.screenSize.y - 1 - pixel.y) + 0.5) * pc.invScreen.y; // upward
    precise float u = x * pc.frameScale.x + pc.frameOffset.x;
    precise float v = y * pc.frameScale.y + pc.frameOffset.y;
    vec3 colour;
    for (int h = 0; h < 3; ++h) {
        precise float phase = ((x + float(h) * pc.subpixel) + y * pc.tilt) * pc.pitch - pc.centre;
        precise float fraction = phase - floor(phase);
        int view = clamp(int(floor(fraction * float(pc.views))), 0, pc.views - 1);
        int channel = pc.bgr != 0u ? 2 - h : h;
        colour[channel] = sampleView(view, u, v, channel);
    }
    imageStore(panel, pixel, vec4(colour / 255.0, 1.0));
}
