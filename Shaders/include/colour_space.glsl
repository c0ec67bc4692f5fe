// RGB -> YUV, BT.601 full range (JFIF): Y in [0, 1], U and V in [-0.5, 0.5]. Mirrors
// Source/Render/ColourSpace.hpp.
#ifndef LF_COLOUR_SPACE_GLSL
#define LF_COLOUR_SPACE_GLSL

vec3 rgbToYuv(vec3 c) {
    return vec3(0.299 * c.r + 0.587 * c.g + 0.114 * c.b, -0.168736 * c.r - 0.331264 * c.g + 0.5 * c.b,
                0.5 * c.r - 0.418688 * c.g - 0.081312 * c.b);
}

#endif
