#version 450
// Samples one layer of a 2D array view at texel centres (nearest filter), so the output equals the uploaded
// layer: proves upload, sampler, combined image sampler descriptors and array views together.
#extension GL_GOOGLE_include_directive : require
#include "TestShared.h"

layout(local_size_x = TEST_GROUP_SIZE, local_size_y = TEST_GROUP_SIZE) in;

layout(push_constant) uniform Push { SamplePush pc; };

layout(set = 0, binding = 0) uniform sampler2DArray views;
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D outImage;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= pc.width || p.y >= pc.height)
        return;
    vec2 uv = (vec2(p) + 0.5) / vec2(pc.width, pc.height);
    imageStore(outImage, ivec2(p), texture(views, vec3(uv, float(pc.layer))));
}
