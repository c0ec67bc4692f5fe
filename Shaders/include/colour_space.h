// RGB -> YUV, BT.601 full range (JFIF): Y in [0, 1], U and V in [-0.5, 0.5]. Shared GLSL/C++ (lf_shared.h);
// include after lf_shared.h.
#ifndef LF_COLOUR_SPACE_H
#define LF_COLOUR_SPACE_H

#ifdef __cplusplus
namespace lf::shader {
#endif

LF_INLINE vec3 rgbToYuv(vec3 c) {
    return vec3(0.299f * c.r + 0.587f * c.g + 0.114f * c.b, -0.168736f * c.r - 0.331264f * c.g + 0.5f * c.b,
                0.5f * c.r - 0.418688f * c.g - 0.081312f * c.b);
}

#ifdef __cplusplus
} // namespace lf::shader
#endif

#endif
