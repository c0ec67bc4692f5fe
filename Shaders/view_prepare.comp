#version 450
// The focus scan's own copy of the views, made once per renderer (and by the node once per uploaded view): converted to YUV (BT.601 full range,
// U and V centred on 0) for the YUV colour distances, and/or 2x down-sampled and blurred for the
// pyramid's coarse level: target texel i = sum of source texels 2i-1 .. 2i+2 (clamped) weighted
// [1 3 3 1]/8 per axis. Both are linear, so their order does not matter. One invocation per target texel
// and layer. Mirrors Source/Render/CpuSampling.cpp (toYuv, downsampled).
#extension GL_GOOGLE_include_directive : require
#include "lf_shared.h"

layout(local_size_x = LF_SCAN_GROUP, local_size_y = LF_SCAN_GROUP) in;

layout(set = 0, binding = 0) uniform sampler2DArray source;
#ifdef LF_PREPARE_RGBA8 // the node's view mip levels (Plugin/Node/ViewLevels): the views' own format
layout(set = 0, binding = 1, rgba8) uniform writeonly image2DArray target;
#else
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray target;
#endif
layout(push_constant) uniform Push { ViewPreparePush pc; };

#include "colour_space.h"

const float kTent[4] = float[4](0.125, 0.375, 0.375, 0.125);

void main() {
    ivec3 at = ivec3(gl_GlobalInvocationID.xy, int(gl_GlobalInvocationID.z) + pc.firstLayer);
    if (any(greaterThanEqual(at.xy, pc.targetSize))) {
        return;
    }
    vec3 colour = vec3(0.0);
    if (pc.downsample != 0) {
        for (int j = 0; j < 4; ++j) {
            int y = clamp(2 * at.y - 1 + j, 0, pc.sourceSize.y - 1);
            vec3 row = vec3(0.0);
            for (int i = 0; i < 4; ++i) {
                int x = clamp(2 * at.x - 1 + i, 0, pc.sourceSize.x - 1);
                row += kTent[i] * texelFetch(source, ivec3(x, y, at.z), 0).rgb;
            }
            colour += kTent[j] * row;
        }
    } else {
        colour = texelFetch(source, at, 0).rgb;
    }
    if (pc.toYuv != 0) {
        colour = rgbToYuv(colour);
    }
    imageStore(target, at, vec4(colour, 1.0));
}
