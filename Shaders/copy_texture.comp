#version 450
// The cheapest full-screen pass that reads a texture: one layer of the views copied to an rgba32f image
// of the same size, one hardware-filtered fetch per pixel. Only the benchmark uses it, as the unit cost
// that synthesis from a given focus map is measured against (docs/benchmarks.md).
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D colour;
layout(push_constant) uniform Push { CopyPush pc; };

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, pc.size))) {
        return;
    }
    vec2 centre = vec2(pixel) + 0.5;
    imageStore(colour, pixel, vec4(textureLod(views, vec3(centre / pc.nativeSize, float(pc.layer)), 0.0).rgb, 1.0));
}
