#pragma once
// Small FFmpeg helpers shared by the encoder and decoder sessions: owning pointers for the C structs,
// FFmpeg error codes turned into lf::Error (av_strerror), and the pixel formats of the codec vocabulary.
// Private to Source/Codec: FFmpeg headers never leak into the module's public headers.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavutil/frame.h>
#include <libavutil/pixfmt.h>
}

#include "Codec/CodecTypes.hpp"
#include "Core/Error.hpp"

#include <memory>
#include <string>

namespace lf::codec::ffmpeg {

struct CodecContextDeleter {
    void operator()(AVCodecContext* context) const { avcodec_free_context(&context); }
};
struct FrameDeleter {
    void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};
struct PacketDeleter {
    void operator()(AVPacket* packet) const { av_packet_free(&packet); }
};
struct BufferDeleter {
    void operator()(AVBufferRef* buffer) const { av_buffer_unref(&buffer); }
};
using CodecContextPtr = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using FramePtr = std::unique_ptr<AVFrame, FrameDeleter>;
using PacketPtr = std::unique_ptr<AVPacket, PacketDeleter>;
using BufferPtr = std::unique_ptr<AVBufferRef, BufferDeleter>;

CodecContextPtr allocateContext(const AVCodec* codec);
FramePtr allocateFrame();
PacketPtr allocatePacket();

// FFmpeg's message for an error code.
std::string errorText(int code);
// Throws lf::Error("<what>: <FFmpeg's message>") when `code` < 0; returns it otherwise. The category: out of
// memory for ENOMEM; unsupported where FFmpeg lacks the codec, option or feature; `otherwise` for the rest
// (BadAsset where FFmpeg read a packet, InvalidArgument where it was given settings or frames).
int check(int code, const std::string& what, Errc otherwise);

// The planar pixel format of a chroma format and bit depth (8 or 10).
AVPixelFormat pixelFormat(ChromaFormat chroma, int bitDepth);
AVColorSpace colourSpace(YuvMatrix matrix);
AVColorRange colourRange(YuvRange range);

} // namespace lf::codec::ffmpeg
