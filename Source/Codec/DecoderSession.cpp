#include "Codec/DecoderSession.hpp"

#include "Codec/FfmpegSupport.hpp"
#include "Codec/YuvConversion.hpp"
#include "Core/Error.hpp"

extern "C" {
#include <libavutil/hwcontext.h>
#include <libavutil/pixdesc.h>
}

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

namespace lf::codec {

namespace {

const char* decoderName(VideoCodec codec) {
    return codec == VideoCodec::Hevc ? "hevc" : "vp9";
}

void defaultLog(const std::string& message) {
    std::fprintf(stderr, "lightfield codec: %s\n", message.c_str());
}

// get_format: the hardware format chosen at open time (kept in `opaque`), else the first software one
// (FFmpeg then decodes in software: e.g. a profile the hardware lacks).
AVPixelFormat pickFormat(AVCodecContext* context, const AVPixelFormat* formats) {
    const auto wanted = AVPixelFormat(reinterpret_cast<intptr_t>(context->opaque));
    for (const AVPixelFormat* f = formats; *f != AV_PIX_FMT_NONE; ++f) {
        if (*f == wanted) {
            return *f;
        }
    }
    for (const AVPixelFormat* f = formats; *f != AV_PIX_FMT_NONE; ++f) {
        const AVPixFmtDescriptor* descriptor = av_pix_fmt_desc_get(*f);
        if (descriptor && !(descriptor->flags & AV_PIX_FMT_FLAG_HWACCEL)) {
            return *f;
        }
    }
    return AV_PIX_FMT_NONE;
}

// The hardware format of `codec` on a device type, or NONE when the decoder cannot use that device.
AVPixelFormat hardwareFormat(const AVCodec* codec, AVHWDeviceType type) {
    for (int i = 0;; ++i) {
        const AVCodecHWConfig* config = avcodec_get_hw_config(codec, i);
        if (!config) {
            return AV_PIX_FMT_NONE;
        }
        if ((config->methods & AV_CODEC_HW_CONFIG_METHOD_HW_DEVICE_CTX) && config->device_type == type) {
            return config->pix_fmt;
        }
    }
}

void copyPlane(const AVFrame* frame, int plane, int width, int height, bool sixteenBit, YuvFrame& out) {
    for (int y = 0; y < height; ++y) {
        const uint8_t* row = frame->data[plane] + ptrdiff_t(y) * frame->linesize[plane];
        if (sixteenBit) {
            std::memcpy(out.planes16[plane].data() + size_t(y) * size_t(width), row, size_t(width) * 2);
        } else {
            std::memcpy(out.planes8[plane].data() + size_t(y) * size_t(width), row, size_t(width));
        }
    }
}

// Semi-planar NV12 / P010 (what hardware decoders hand back) split into planar U and V.
void splitInterleaved(const AVFrame* frame, bool sixteenBit, YuvFrame& out) {
    const int cw = out.planeWidth(1);
    for (int y = 0; y < out.planeHeight(1); ++y) {
        const uint8_t* row = frame->data[1] + ptrdiff_t(y) * frame->linesize[1];
        for (int x = 0; x < cw; ++x) {
            const size_t index = size_t(y) * size_t(cw) + size_t(x);
            if (sixteenBit) {
                uint16_t u = 0, v = 0;
                std::memcpy(&u, row + 4 * x, 2);
                std::memcpy(&v, row + 4 * x + 2, 2);
                out.planes16[1][index] = uint16_t(u >> 6); // P010 keeps the 10 bits in the high bits
                out.planes16[2][index] = uint16_t(v >> 6);
            } else {
                out.planes8[1][index] = row[2 * x];
                out.planes8[2][index] = row[2 * x + 1];
            }
        }
    }
}

} // namespace

struct DecoderSession::Impl {
    StreamDescription description;
    DecoderOptions options;
    ffmpeg::CodecContextPtr context;
    ffmpeg::BufferPtr device;
    ffmpeg::PacketPtr packet;
    ffmpeg::FramePtr frame;
    ffmpeg::FramePtr transfer;
    bool hardware = false;

    void log(const std::string& message) const { options.log ? options.log(message) : defaultLog(message); }

    void tryHardware(const AVCodec* codec) {
        static constexpr AVHWDeviceType kTypes[] = {AV_HWDEVICE_TYPE_CUDA, AV_HWDEVICE_TYPE_VAAPI,
                                                    AV_HWDEVICE_TYPE_VDPAU};
        std::string tried;
        for (const AVHWDeviceType type : kTypes) {
            const AVPixelFormat format = hardwareFormat(codec, type);
            const char* name = av_hwdevice_get_type_name(type);
            if (format == AV_PIX_FMT_NONE) {
                continue;
            }
            AVBufferRef* created = nullptr;
            const int result = av_hwdevice_ctx_create(&created, type, nullptr, nullptr, 0);
            if (result < 0) {
                tried += std::string(tried.empty() ? "" : ", ") + name + ": " + ffmpeg::errorText(result);
                continue;
            }
            device.reset(created);
            context->hw_device_ctx = av_buffer_ref(created);
            context->opaque = reinterpret_cast<void*>(intptr_t(format));
            context->get_format = pickFormat;
            hardware = true;
            log(std::string("hardware decoding with ") + name);
            return;
        }
        log("hardware decoding unavailable (" +
            (tried.empty() ? std::string("no device type offered") : tried) + "), decoding in software");
    }

    YuvFrame convert(const AVFrame* picture) const {
        YuvFrame out;
        out.width = description.width;
        out.height = description.height;
        out.chroma = description.chroma;
        out.bitDepth = description.bitDepth;
        const bool sixteenBit = description.bitDepth > 8;
        for (int plane = 0; plane < 3; ++plane) {
            const size_t samples = size_t(out.planeWidth(plane)) * size_t(out.planeHeight(plane));
            sixteenBit ? out.planes16[plane].resize(samples) : out.planes8[plane].resize(samples);
        }
        const auto format = AVPixelFormat(picture->format);
        const bool interleaved = format == AV_PIX_FMT_NV12 || format == AV_PIX_FMT_P010LE;
        if (!interleaved && format != ffmpeg::pixelFormat(description.chroma, description.bitDepth)) {
            const char* name = av_get_pix_fmt_name(format);
            fail(Errc::BadAsset, "decoded picture is ", name ? name : "of an unknown format",
                 ", the stream describes ",
                 av_get_pix_fmt_name(ffmpeg::pixelFormat(description.chroma, description.bitDepth)));
        }
        if (interleaved &&
            (description.chroma != ChromaFormat::Yuv420 || (format == AV_PIX_FMT_P010LE) != sixteenBit)) {
            fail(Errc::Unsupported, "hardware decoder returned ", av_get_pix_fmt_name(format),
                 " for a stream of a different format");
        }
        copyPlane(picture, 0, out.width, out.height, sixteenBit, out);
        if (interleaved) {
            if (sixteenBit) {
                for (uint16_t& value : out.planes16[0]) {
                    value = uint16_t(value >> 6);
                }
            }
            splitInterleaved(picture, sixteenBit, out);
        } else {
            copyPlane(picture, 1, out.planeWidth(1), out.planeHeight(1), sixteenBit, out);
            copyPlane(picture, 2, out.planeWidth(2), out.planeHeight(2), sixteenBit, out);
        }
        return out;
    }
};

DecoderSession::DecoderSession(const StreamDescription& description, std::span<const uint8_t> extradata,
                               const DecoderOptions& options)
    : impl_(std::make_unique<Impl>()) {
    Impl& impl = *impl_;
    impl.description = description;
    impl.options = options;
    if (description.width <= 0 || description.height <= 0) {
        fail(Errc::BadAsset, "stream describes an invalid view size ", description.width, " x ",
             description.height);
    }
    const AVCodec* codec = avcodec_find_decoder_by_name(decoderName(description.codec));
    if (!codec) {
        fail(Errc::Unsupported, "this FFmpeg build has no ", decoderName(description.codec), " decoder");
    }
    impl.context = ffmpeg::allocateContext(codec);
    AVCodecContext* context = impl.context.get();
    context->thread_count = std::max(1, options.threads);
    context->thread_type = FF_THREAD_SLICE;
    context->err_recognition = AV_EF_EXPLODE | AV_EF_BITSTREAM | AV_EF_BUFFER;
    if (!extradata.empty()) {
        context->extradata =
            static_cast<uint8_t*>(av_mallocz(extradata.size() + AV_INPUT_BUFFER_PADDING_SIZE));
        if (!context->extradata) {
            fail(Errc::OutOfMemory, "out of memory for the decoder's parameter sets");
        }
        std::memcpy(context->extradata, extradata.data(), extradata.size());
        context->extradata_size = int(extradata.size());
    }
    if (options.hardware) {
        impl.tryHardware(codec);
    }
    ffmpeg::check(avcodec_open2(context, codec, nullptr),
                  std::string("opening the ") + decoderName(description.codec) + " decoder", Errc::BadAsset);
    impl.packet = ffmpeg::allocatePacket();
    impl.frame = ffmpeg::allocateFrame();
    impl.transfer = ffmpeg::allocateFrame();
}

DecoderSession::~DecoderSession() = default;

bool DecoderSession::usingHardware() const {
    return impl_->hardware;
}

YuvFrame DecoderSession::decode(std::span<const uint8_t> bytes) {
    Impl& impl = *impl_;
    if (bytes.empty()) {
        fail(Errc::BadAsset, "cannot decode an empty packet");
    }
    AVPacket* packet = impl.packet.get();
    av_packet_unref(packet);
    ffmpeg::check(av_new_packet(packet, int(bytes.size())), "allocating a decoder packet", Errc::BadAsset);
    std::memcpy(packet->data, bytes.data(), bytes.size());
    const std::string name = decoderName(impl.description.codec);
    ffmpeg::check(avcodec_send_packet(impl.context.get(), packet), name + " decoder rejected a packet",
                  Errc::BadAsset);
    AVFrame* frame = impl.frame.get();
    const int received = avcodec_receive_frame(impl.context.get(), frame);
    if (received == AVERROR(EAGAIN)) {
        fail(Errc::BadAsset, name, " decoder gave no picture for a ", bytes.size(),
             "-byte packet (corrupt or incomplete data)");
    }
    ffmpeg::check(received, name + " decoder failed", Errc::BadAsset);
    if (frame->decode_error_flags != 0 || (frame->flags & AV_FRAME_FLAG_CORRUPT)) {
        av_frame_unref(frame);
        fail(Errc::BadAsset, name, " decoder found corrupt data in a ", bytes.size(), "-byte packet");
    }
    if (frame->width != impl.description.width || frame->height != impl.description.height) {
        const int width = frame->width, height = frame->height;
        av_frame_unref(frame);
        fail(Errc::BadAsset, "decoded picture is ", width, " x ", height, ", the stream describes ",
             impl.description.width, " x ", impl.description.height);
    }
    const AVFrame* picture = frame;
    if (frame->hw_frames_ctx) {
        av_frame_unref(impl.transfer.get());
        ffmpeg::check(av_hwframe_transfer_data(impl.transfer.get(), frame, 0),
                      "copying a hardware picture to memory", Errc::BadAsset);
        picture = impl.transfer.get();
    }
    YuvFrame out = impl.convert(picture);
    av_frame_unref(frame);
    return out;
}

} // namespace lf::codec
