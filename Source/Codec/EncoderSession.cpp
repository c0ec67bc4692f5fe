#include "Codec/EncoderSession.hpp"

#include "Codec/FfmpegSupport.hpp"
#include "Core/Error.hpp"

extern "C" {
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
}

#include <cstring>
#include <string>

namespace lf::codec {

namespace {

const AVCodec* findEncoder(VideoCodec codec) {
    const AVCodec* encoder = avcodec_find_encoder_by_name(encoderName(codec));
    if (!encoder) {
        fail(Errc::Unsupported, "this FFmpeg build has no ", encoderName(codec), " encoder");
    }
    return encoder;
}

// libx265 parameters (docs/codec.md): no scene cuts, no B-frames, no cu-tree, no info SEI, closed GOPs,
// no thread pool and one frame thread, so the same frames give the same bytes, and every single-I pair
// gives the same I-frame. 32 x 32 CTUs: with 64 x 64 ones x265 3.5 reads uninitialised analysis buffers
// (valgrind: Yuv::create in Analysis::create) and its output depends on what the heap held before.
std::string x265Parameters(int keyInterval) {
    const std::string key = std::to_string(keyInterval);
    return "keyint=" + key + ":min-keyint=" + key +
           ":scenecut=0:bframes=0:b-adapt=0:cutree=0:info=0:open-gop=0:ctu=32:pools=none:frame-threads=1"
           ":lookahead-slices=0:log-level=error";
}

void setOption(AVCodecContext* context, const char* name, const std::string& value) {
    ffmpeg::check(av_opt_set(context->priv_data, name, value.c_str(), 0),
                  std::string("setting encoder option ") + name + "=" + value, Errc::InvalidArgument);
}

void configureVp9(AVCodecContext* context, const EncoderConfig& config) {
    context->bit_rate = 0; // with crf: constant quality (VPX_Q)
    setOption(context, "crf", std::to_string(config.crf));
    setOption(context, "deadline", "good");
    setOption(context, "cpu-used", "2");
    setOption(context, "lag-in-frames", "0");
    setOption(context, "auto-alt-ref", "0");
    setOption(context, "row-mt", "0");
    setOption(context, "tile-columns", "0");
}

void configureHevc(AVCodecContext* context, const EncoderConfig& config) {
    context->flags |= AV_CODEC_FLAG_GLOBAL_HEADER; // parameter sets in extradata, packets hold slices only
    setOption(context, "crf", std::to_string(config.crf));
    setOption(context, "preset", "medium");
    setOption(context, "forced-idr", "1");
    setOption(context, "x265-params", x265Parameters(config.keyInterval));
}

void copyPlanes(const YuvFrame& source, AVFrame* frame) {
    for (int plane = 0; plane < 3; ++plane) {
        const int width = source.planeWidth(plane);
        const size_t rowBytes = size_t(width) * (source.bitDepth > 8 ? 2 : 1);
        for (int y = 0; y < source.planeHeight(plane); ++y) {
            uint8_t* row = frame->data[plane] + ptrdiff_t(y) * frame->linesize[plane];
            const void* from =
                source.bitDepth > 8
                    ? static_cast<const void*>(source.planes16[plane].data() + size_t(y) * size_t(width))
                    : static_cast<const void*>(source.planes8[plane].data() + size_t(y) * size_t(width));
            std::memcpy(row, from, rowBytes);
        }
    }
}

} // namespace

const char* encoderName(VideoCodec codec) {
    return codec == VideoCodec::Hevc ? "libx265" : "libvpx-vp9";
}

bool encoderSupports(VideoCodec codec, ChromaFormat chroma, int bitDepth) {
    if (bitDepth != 8 && bitDepth != 10) {
        return false;
    }
    const AVCodec* encoder = avcodec_find_encoder_by_name(encoderName(codec));
    if (!encoder || !encoder->pix_fmts) {
        return false;
    }
    const AVPixelFormat wanted = ffmpeg::pixelFormat(chroma, bitDepth);
    for (const AVPixelFormat* format = encoder->pix_fmts; *format != AV_PIX_FMT_NONE; ++format) {
        if (*format == wanted) {
            return true;
        }
    }
    return false;
}

struct EncoderSession::Impl {
    EncoderConfig config;
    ffmpeg::CodecContextPtr context;
    ffmpeg::FramePtr frame;
    ffmpeg::PacketPtr packet;
    int64_t nextPts = 0;

    std::vector<EncoderOutput> drain() {
        std::vector<EncoderOutput> outputs;
        while (true) {
            const int result = avcodec_receive_packet(context.get(), packet.get());
            if (result == AVERROR(EAGAIN) || result == AVERROR_EOF) {
                return outputs;
            }
            ffmpeg::check(result, std::string(encoderName(config.codec)) + " failed to encode",
                          Errc::InvalidArgument);
            EncoderOutput output;
            output.bytes.assign(packet->data, packet->data + packet->size);
            output.key = (packet->flags & AV_PKT_FLAG_KEY) != 0;
            outputs.push_back(std::move(output));
            av_packet_unref(packet.get());
        }
    }
};

EncoderSession::EncoderSession(const EncoderConfig& config) : impl_(std::make_unique<Impl>()) {
    impl_->config = config;
    if (!encoderSupports(config.codec, config.format.chroma, config.format.bitDepth)) {
        fail(Errc::Unsupported, "this FFmpeg build's ", encoderName(config.codec), " does not encode ",
             av_get_pix_fmt_name(ffmpeg::pixelFormat(config.format.chroma, config.format.bitDepth)));
    }
    const AVCodec* encoder = findEncoder(config.codec);
    impl_->context = ffmpeg::allocateContext(encoder);
    AVCodecContext* context = impl_->context.get();
    context->width = config.width;
    context->height = config.height;
    context->pix_fmt = ffmpeg::pixelFormat(config.format.chroma, config.format.bitDepth);
    context->time_base = AVRational{1, 30};
    context->framerate = AVRational{30, 1};
    context->gop_size = config.keyInterval;
    context->keyint_min = config.keyInterval;
    context->max_b_frames = 0;
    context->thread_count = 1;
    context->colorspace = ffmpeg::colourSpace(config.format.matrix);
    context->color_range = ffmpeg::colourRange(config.format.range);
    context->color_primaries =
        config.format.matrix == YuvMatrix::Bt601 ? AVCOL_PRI_SMPTE170M : AVCOL_PRI_BT709;
    context->color_trc = config.format.matrix == YuvMatrix::Bt601 ? AVCOL_TRC_SMPTE170M : AVCOL_TRC_BT709;
    if (config.codec == VideoCodec::Hevc) {
        configureHevc(context, config);
    } else {
        configureVp9(context, config);
    }
    ffmpeg::check(avcodec_open2(context, encoder, nullptr),
                  std::string("opening ") + encoderName(config.codec), Errc::InvalidArgument);

    impl_->frame = ffmpeg::allocateFrame();
    impl_->packet = ffmpeg::allocatePacket();
}

EncoderSession::~EncoderSession() = default;

std::vector<EncoderOutput> EncoderSession::encode(const YuvFrame& source, FrameRole role) {
    Impl& impl = *impl_;
    if (source.width != impl.config.width || source.height != impl.config.height ||
        source.chroma != impl.config.format.chroma || source.bitDepth != impl.config.format.bitDepth) {
        fail(Errc::InvalidArgument, "frame ", source.width, " x ", source.height,
             " does not match the encoder's ", impl.config.width, " x ", impl.config.height);
    }
    AVFrame* frame = impl.frame.get();
    av_frame_unref(frame);
    frame->format = impl.context->pix_fmt;
    frame->width = source.width;
    frame->height = source.height;
    ffmpeg::check(av_frame_get_buffer(frame, 0), "allocating an encoder frame", Errc::InvalidArgument);
    // Row padding is never part of the picture, but an encoder may read it: keep it defined.
    for (AVBufferRef* buffer : frame->buf) {
        if (buffer) {
            std::memset(buffer->data, 0, buffer->size);
        }
    }
    copyPlanes(source, frame);
    frame->pts = impl.nextPts++;
    frame->pict_type = role == FrameRole::Intra ? AV_PICTURE_TYPE_I : AV_PICTURE_TYPE_NONE;
    ffmpeg::check(avcodec_send_frame(impl.context.get(), frame),
                  std::string(encoderName(impl.config.codec)) + " refused a frame", Errc::InvalidArgument);
    return impl.drain();
}

std::vector<EncoderOutput> EncoderSession::finish() {
    ffmpeg::check(avcodec_send_frame(impl_->context.get(), nullptr), "flushing the encoder",
                  Errc::InvalidArgument);
    return impl_->drain();
}

std::vector<uint8_t> EncoderSession::extradata() const {
    const AVCodecContext* context = impl_->context.get();
    if (!context->extradata || context->extradata_size <= 0) {
        return {};
    }
    return {context->extradata, context->extradata + context->extradata_size};
}

} // namespace lf::codec
