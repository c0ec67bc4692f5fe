// Push constants of yuv_to_rgb.comp, shared by GLSL and C++ (Source/Codec/GpuYuvToRgb.cpp).
#ifndef LF_YUV_TO_RGB_H
#define LF_YUV_TO_RGB_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace lf::shader {
using uint = std::uint32_t;
using vec4 = glm::vec4;
using ivec2 = glm::ivec2;
#endif

#define LF_YUV_GROUP 8

// The planes are one tightly packed buffer of samples (Y, then U, then V; bytes for 8-bit, 16-bit
// little-endian words for 10-bit) read as uints. rgb = rows * (y', cb, cr) with
// y' = (Y - scales.x) * scales.y and c = (C - scales.z) * scales.w (Codec/YuvConversion.hpp).
struct YuvToRgbPush {
    vec4 scales; // yOffset, yScale, cOffset, cScale
    vec4 rowR;   // xyz: the matrix row of R
    vec4 rowG;
    vec4 rowB;
    ivec2 size;       // luma samples
    ivec2 chromaSize; // samples of U and V
    uint uOffset;     // first U sample, in samples from the start
    uint vOffset;
    uint sixteenBit; // 1: 16-bit samples
    uint layer;      // destination array layer
};

#ifdef __cplusplus
static_assert(sizeof(YuvToRgbPush) == 96, "YuvToRgbPush layout drifted from GLSL");
} // namespace lf::shader
#endif

#endif
