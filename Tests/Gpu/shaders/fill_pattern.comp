#version 450
// Writes a pattern that depends on two specialisation constants and the push constants, so a test can check
// that every value reached the shader: buffer[i] = i * SCALE + offset; image = (x, y, buffer[i] * FACTOR + bias, 1).
#extension GL_GOOGLE_include_directive : require
#include "TestShared.h"

layout(local_size_x = TEST_GROUP_SIZE, local_size_y = TEST_GROUP_SIZE) in;

layout(constant_id = 0) const uint SCALE = 1;
layout(constant_id = 1) const float FACTOR = 1.0;

layout(push_constant) uniform Push { PatternPush pc; };

layout(set = 0, binding = 0, rgba32f) uniform writeonly image2D outImage;
layout(set = 0, binding = 1, std430) writeonly buffer OutValues { uint values[]; };

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= pc.width || p.y >= pc.height)
        return;
    uint index = p.y * pc.width + p.x;
    uint value = index * SCALE + pc.offset;
    values[index] = value;
    imageStore(outImage, ivec2(p), vec4(float(p.x), float(p.y), float(value) * FACTOR + pc.bias, 1.0));
}
