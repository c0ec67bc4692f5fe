#include "Codec/FfmpegSupport.hpp"

#include "Core/Error.hpp"

namespace lf::codec::ffmpeg {

CodecContextPtr allocateContext(const AVCodec* codec) {
    CodecContextPtr context(avcodec_alloc_context3(codec));
    if (!context) {
        fail(Errc::OutOfMemory, "out of memory allocating an FFmpeg codec context");
    }
    return context;
}

FramePtr allocateFrame() {
    FramePtr frame(av_frame_alloc());
    if (!frame) {
        fail(Errc::OutOfMemory, "out of memory allocating an FFmpeg frame");
    }
    return frame;
}

PacketPtr allocatePacket() {
    PacketPtr packet(av_packet_alloc());
    if (!packet) {
        fail(Errc::OutOfMemory, "out of memory allocating an FFmpeg packet");
    }
    return packet;
}

std::string errorText(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    if (av_strerror(code, text, sizeof(text)) < 0) {
        return "FFmpeg error " + std::to_string(code);
    }
    return text;
}

namespace {

Errc errcOf(int code, Errc otherwise) {
    if (code == AVERROR(ENOMEM))
        return Errc::OutOfMemory;
    if (code == AVERROR_DECODER_NOT_FOUND || code == AVERROR_ENCODER_NOT_FOUND ||
        code == AVERROR_OPTION_NOT_FOUND || code == AVERROR_PATCHWELCOME || code == AVERROR(ENOSYS))
        return Errc::Unsupported;
    return otherwise;
}

} // namespace

int check(int code, const std::string& what, Errc otherwise) {
    if (code < 0) {
        fail(errcOf(code, otherwise), what, ": ", errorText(code));
    }
    return code;
}

AVPixelFormat pixelFormat(ChromaFormat chroma, int bitDepth) {
    const bool yuv444 = chroma == ChromaFormat::Yuv444;
    if (bitDepth == 8) {
        return yuv444 ? AV_PIX_FMT_YUV444P : AV_PIX_FMT_YUV420P;
    }
    if (bitDepth == 10) {
        return yuv444 ? AV_PIX_FMT_YUV444P10LE : AV_PIX_FMT_YUV420P10LE;
    }
    fail(Errc::InvalidArgument, "bit depth ", bitDepth, " is not supported (8 or 10)");
}

AVColorSpace colourSpace(YuvMatrix matrix) {
    return matrix == YuvMatrix::Bt601 ? AVCOL_SPC_SMPTE170M : AVCOL_SPC_BT709;
}

AVColorRange colourRange(YuvRange range) {
    return range == YuvRange::Full ? AVCOL_RANGE_JPEG : AVCOL_RANGE_MPEG;
}

} // namespace lf::codec::ffmpeg
