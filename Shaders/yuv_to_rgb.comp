#version 450
// Decoded Y'CbCr planes -> an RGBA8 layer: what playback does after uploading a view's planes (planes are
// a third to a half of RGBA). Mirrors codec::yuvToRgb (Source/Codec/YuvConversion.cpp) exactly: the same
// integer chroma upsampling (bilinear between centre-sited 4:2:0 samples, weights 9/3/3/1 over 16), then
// the same float transform, so results match the CPU within 1 LSB.
#extension GL_GOOGLE_include_directive : require
#include "yuv_to_rgb.h"

layout(local_size_x = LF_YUV_GROUP, local_size_y = LF_YUV_GROUP) in;

layout(set = 0, binding = 0, std430) readonly buffer Planes { uint words[]; };
layout(set = 0, binding = 1, rgba8) uniform writeonly image2DArray target;
layout(push_constant) uniform Push { YuvToRgbPush pc; };

int sampleAt(uint index) {
    if (pc.sixteenBit != 0u) {
        return int((words[index >> 1] >> ((index & 1u) * 16u)) & 0xFFFFu);
    }
    return int((words[index >> 2] >> ((index & 3u) * 8u)) & 0xFFu);
}

int chromaSample(uint planeOffset, ivec2 p) {
    return sampleAt(planeOffset + uint(p.y * pc.chromaSize.x + p.x));
}

// Chroma at luma pixel `pixel`, times 16.
int chromaTimes16(uint planeOffset, ivec2 pixel) {
    if (pc.chromaSize == pc.size) {
        return 16 * chromaSample(planeOffset, pixel);
    }
    ivec2 c = pixel / 2;
    ivec2 n = clamp(c + ivec2((pixel.x & 1) != 0 ? 1 : -1, (pixel.y & 1) != 0 ? 1 : -1), ivec2(0), pc.chromaSize - 1);
    return 9 * chromaSample(planeOffset, c) + 3 * chromaSample(planeOffset, ivec2(n.x, c.y)) +
           3 * chromaSample(planeOffset, ivec2(c.x, n.y)) + chromaSample(planeOffset, n);
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, pc.size))) {
        return;
    }
    float luma = (float(sampleAt(uint(pixel.y * pc.size.x + pixel.x))) - pc.scales.x) * pc.scales.y;
    float cb = (float(chromaTimes16(pc.uOffset, pixel)) * (1.0 / 16.0) - pc.scales.z) * pc.scales.w;
    float cr = (float(chromaTimes16(pc.vOffset, pixel)) * (1.0 / 16.0) - pc.scales.z) * pc.scales.w;
    vec3 yuv = vec3(luma, cb, cr);
    vec3 rgb = clamp(vec3(dot(pc.rowR.xyz, yuv), dot(pc.rowG.xyz, yuv), dot(pc.rowB.xyz, yuv)), 0.0, 1.0);
    imageStore(target, ivec3(pixel, int(pc.layer)), vec4(rgb, 1.0));
}
