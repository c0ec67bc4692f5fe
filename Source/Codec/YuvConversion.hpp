#pragma once
// RGB <-> Y'CbCr for the codec layer. Encoding (rgbToYuv) is integer fixed point so the same views give
// the same planes on every machine (the cooker's bytes depend on it). Decoding (yuvToRgb) is the CPU
// reference of Shaders/yuv_to_rgb.comp: the same transform (yuvToRgbTransform) and the same chroma
// upsampling, so the GPU result matches it within 1 LSB.
//
// Chroma of 4:2:0 is sited at the centre of each 2 x 2 luma block (the encoder averages the block; the
// decoder interpolates bilinearly with weights 9/16, 3/16, 3/16, 1/16, edges clamped).
#include "Codec/CodecTypes.hpp"
#include "Core/Image.hpp"

namespace lf::codec {

struct YuvFormat {
    ChromaFormat chroma = ChromaFormat::Yuv420;
    int bitDepth = 8; // 8 or 10
    YuvMatrix matrix = YuvMatrix::Bt709;
    YuvRange range = YuvRange::Limited;
};

// Planar Y'CbCr of an RGBA8 view (alpha ignored). Throws lf::Error for an empty image or a bit depth
// other than 8 or 10.
YuvFrame rgbToYuv(const ImageRGBA8& image, const YuvFormat& format);

// rgb = matrix * (y', cb, cr) with y' = (Y - yOffset) * yScale and c = (C - cOffset) * cScale, where Y and
// C are code values; then clamped to [0, 1] and rounded to 8 bits. Laid out as the shader's push constants.
struct YuvToRgbTransform {
    float yOffset = 0.0f;
    float yScale = 1.0f;
    float cOffset = 0.0f;
    float cScale = 1.0f;
    float matrix[3][3] = {}; // rows R, G, B; columns Y', Cb, Cr
};
YuvToRgbTransform yuvToRgbTransform(YuvMatrix matrix, YuvRange range, int bitDepth);

// The RGBA8 view (alpha 255) of a decoded frame. Throws lf::Error when the planes do not match the
// frame's size, chroma format and bit depth.
ImageRGBA8 yuvToRgb(const YuvFrame& frame, YuvMatrix matrix, YuvRange range);

// Throws lf::Error unless `frame` holds planes of the sizes its fields promise.
void validateFrame(const YuvFrame& frame);

} // namespace lf::codec
