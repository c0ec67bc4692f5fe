#include "Codec/LibvpxSession.hpp"

#include "Core/Error.hpp"

#include <vpx/vp8cx.h>
#include <vpx/vpx_encoder.h>

#include <cstring>

namespace lf::codec {

namespace {

// Predict from LAST (the key frame) only; update no reference slot and no entropy context.
constexpr vpx_enc_frame_flags_t kPredictedFromLastFlags = VP8_EFLAG_NO_REF_GF | VP8_EFLAG_NO_REF_ARF |
                                                          VP8_EFLAG_NO_UPD_LAST | VP8_EFLAG_NO_UPD_GF |
                                                          VP8_EFLAG_NO_UPD_ARF | VP8_EFLAG_NO_UPD_ENTROPY;
constexpr int kCpuUsed = 2; // as the FFmpeg sessions (docs/codec.md)

bool highBitDepth(const YuvFormat& format) {
    return format.bitDepth > 8;
}

vpx_img_fmt_t imageFormat(const YuvFormat& format) {
    const bool full = format.chroma == ChromaFormat::Yuv444;
    if (highBitDepth(format)) {
        return full ? VPX_IMG_FMT_I44416 : VPX_IMG_FMT_I42016;
    }
    return full ? VPX_IMG_FMT_I444 : VPX_IMG_FMT_I420;
}

// A libvpx result's category (docs/errors.md): it was given settings and frames, not packets.
Errc errcOf(vpx_codec_err_t result) {
    switch (result) {
    case VPX_CODEC_MEM_ERROR:
        return Errc::OutOfMemory;
    case VPX_CODEC_ABI_MISMATCH:
    case VPX_CODEC_INCAPABLE:
    case VPX_CODEC_UNSUP_BITSTREAM:
    case VPX_CODEC_UNSUP_FEATURE:
        return Errc::Unsupported;
    default:
        return Errc::InvalidArgument;
    }
}

// VP9 profiles: 0 = 8-bit 4:2:0, 1 = 8-bit 4:4:4, 2 = 10-bit 4:2:0, 3 = 10-bit 4:4:4.
unsigned profile(const YuvFormat& format) {
    return (highBitDepth(format) ? 2u : 0u) + (format.chroma == ChromaFormat::Yuv444 ? 1u : 0u);
}

int planeWidth(const vpx_image_t& image, int plane) {
    return plane == 0 ? int(image.d_w) : int((image.d_w + image.x_chroma_shift) >> image.x_chroma_shift);
}
int planeHeight(const vpx_image_t& image, int plane) {
    return plane == 0 ? int(image.d_h) : int((image.d_h + image.y_chroma_shift) >> image.y_chroma_shift);
}

// A picture in our own buffer with a border around every plane: libvpx's reference copies
// (VP8_COPY_REFERENCE) write the frame rows and columns rounded up to 8 and then extend the copy's borders,
// by (stride - w) / 2 samples on each side, so a picture without that room is overrun (it was, at 48 x 48).
struct Image {
    static constexpr int kBorder = 64; // samples, even, on every side of every plane
    vpx_image_t image{};
    std::vector<std::uint8_t> buffer;

    explicit Image(const LibvpxConfig& config) {
        const YuvFormat& f = config.format;
        const int bytes = highBitDepth(f) ? 2 : 1;
        const int shift = f.chroma == ChromaFormat::Yuv420 ? 1 : 0;
        const int width = (config.width + 7) & ~7; // what libvpx codes and copies
        const int height = (config.height + 7) & ~7;
        const int sizes[3][2] = {{width, height},
                                 {(width + shift) >> shift, (height + shift) >> shift},
                                 {(width + shift) >> shift, (height + shift) >> shift}};
        std::size_t offsets[3] = {};
        std::size_t total = 0;
        for (int plane = 0; plane < 3; ++plane) {
            const std::size_t stride = std::size_t(sizes[plane][0] + 2 * kBorder) * std::size_t(bytes);
            image.stride[plane] = int(stride);
            offsets[plane] =
                total + (std::size_t(kBorder) * stride + std::size_t(kBorder) * std::size_t(bytes));
            total += stride * std::size_t(sizes[plane][1] + 2 * kBorder);
        }
        buffer.assign(total, 0); // padding is never part of the picture, but keep every byte defined
        image.fmt = imageFormat(f);
        image.cs = f.matrix == YuvMatrix::Bt601 ? VPX_CS_BT_601 : VPX_CS_BT_709;
        image.range = f.range == YuvRange::Full ? VPX_CR_FULL_RANGE : VPX_CR_STUDIO_RANGE;
        image.w = unsigned(width);
        image.h = unsigned(height);
        image.bit_depth = unsigned(f.bitDepth);
        image.d_w = image.r_w = unsigned(config.width);
        image.d_h = image.r_h = unsigned(config.height);
        image.x_chroma_shift = image.y_chroma_shift = unsigned(shift);
        for (int plane = 0; plane < 3; ++plane) {
            image.planes[plane] = buffer.data() + offsets[plane];
        }
        image.bps = (f.chroma == ChromaFormat::Yuv420 ? 12 : 24) * bytes;
        image.img_data = buffer.data();
    }
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;

    void fill(const YuvFrame& frame) {
        for (int plane = 0; plane < 3; ++plane) {
            const std::size_t width = std::size_t(frame.planeWidth(plane));
            for (int y = 0; y < frame.planeHeight(plane); ++y) {
                std::uint8_t* row = image.planes[plane] + std::ptrdiff_t(y) * image.stride[plane];
                if (frame.bitDepth > 8) {
                    std::memcpy(row, frame.planes16[plane].data() + std::size_t(y) * width, width * 2);
                } else {
                    std::memcpy(row, frame.planes8[plane].data() + std::size_t(y) * width, width);
                }
            }
        }
    }

    YuvFrame read(const YuvFormat& format) const {
        YuvFrame frame;
        frame.width = int(image.d_w);
        frame.height = int(image.d_h);
        frame.chroma = format.chroma;
        frame.bitDepth = format.bitDepth;
        for (int plane = 0; plane < 3; ++plane) {
            const std::size_t width = std::size_t(planeWidth(image, plane));
            const int height = planeHeight(image, plane);
            if (format.bitDepth > 8) {
                frame.planes16[plane].resize(width * std::size_t(height));
            } else {
                frame.planes8[plane].resize(width * std::size_t(height));
            }
            for (int y = 0; y < height; ++y) {
                const std::uint8_t* row = image.planes[plane] + std::ptrdiff_t(y) * image.stride[plane];
                if (format.bitDepth > 8) {
                    std::memcpy(frame.planes16[plane].data() + std::size_t(y) * width, row, width * 2);
                } else {
                    std::memcpy(frame.planes8[plane].data() + std::size_t(y) * width, row, width);
                }
            }
        }
        return frame;
    }
};

} // namespace

struct LibvpxSession::Impl {
    LibvpxConfig config;
    vpx_codec_ctx_t codec{};
    bool open = false;
    Image picture;
    std::int64_t nextPts = 0;

    explicit Impl(const LibvpxConfig& c) : config(c), picture(c) {}
    ~Impl() {
        if (open) {
            vpx_codec_destroy(&codec);
        }
    }

    void check(vpx_codec_err_t result, const char* what) {
        if (result != VPX_CODEC_OK) {
            const char* detail = open ? vpx_codec_error_detail(&codec) : nullptr;
            fail(errcOf(result), "libvpx-vp9 ", what, ": ", vpx_codec_err_to_string(result),
                 detail ? " (" : "", detail ? detail : "", detail ? ")" : "");
        }
    }

    template <typename Value>
    void control(int id, Value value, const char* what) {
        check(vpx_codec_control_(&codec, id, value), what);
    }

    std::vector<uint8_t> encode(const YuvFrame& frame, vpx_enc_frame_flags_t flags, unsigned long deadline,
                                bool expectKey) {
        validateFrame(frame);
        if (frame.width != config.width || frame.height != config.height ||
            frame.chroma != config.format.chroma || frame.bitDepth != config.format.bitDepth) {
            fail(Errc::InvalidArgument, "frame ", frame.width, " x ", frame.height,
                 " does not match the encoder's ", config.width, " x ", config.height);
        }
        picture.fill(frame);
        check(vpx_codec_encode(&codec, &picture.image, nextPts++, 1, flags, deadline), "failed to encode");
        std::vector<uint8_t> bytes;
        int frames = 0;
        bool key = false;
        vpx_codec_iter_t iterator = nullptr;
        while (const vpx_codec_cx_pkt_t* packet = vpx_codec_get_cx_data(&codec, &iterator)) {
            if (packet->kind != VPX_CODEC_CX_FRAME_PKT) {
                continue;
            }
            const auto* data = static_cast<const std::uint8_t*>(packet->data.frame.buf);
            bytes.insert(bytes.end(), data, data + packet->data.frame.sz);
            key = (packet->data.frame.flags & VPX_FRAME_IS_KEY) != 0;
            ++frames;
        }
        if (frames != 1 || key != expectKey) {
            fail(Errc::Unsupported, "libvpx-vp9 gave ", frames, " frame(s) (", key ? "intra" : "predicted",
                 ") where the scheme needs "
                 "one ",
                 expectKey ? "intra" : "predicted", " frame");
        }
        return bytes;
    }
};

LibvpxSession::LibvpxSession(const LibvpxConfig& config) : impl_(std::make_unique<Impl>(config)) {
    Impl& impl = *impl_;
    vpx_codec_iface_t* const vp9 = vpx_codec_vp9_cx();
    vpx_codec_enc_cfg_t settings;
    impl.check(vpx_codec_enc_config_default(vp9, &settings, 0), "has no default configuration");
    settings.g_w = unsigned(config.width);
    settings.g_h = unsigned(config.height);
    settings.g_profile = profile(config.format);
    settings.g_bit_depth = highBitDepth(config.format) ? VPX_BITS_10 : VPX_BITS_8;
    settings.g_input_bit_depth = unsigned(config.format.bitDepth);
    settings.g_timebase = {1, 30};
    settings.g_threads = 1;
    settings.g_lag_in_frames = 0;
    settings.g_pass = VPX_RC_ONE_PASS;
    settings.g_error_resilient = VPX_ERROR_RESILIENT_DEFAULT;
    settings.rc_end_usage = VPX_Q; // constant quality: the CQ level below
    settings.kf_mode = VPX_KF_DISABLED;
    const vpx_codec_flags_t flags = highBitDepth(config.format) ? VPX_CODEC_USE_HIGHBITDEPTH : 0;
    impl.check(vpx_codec_enc_init(&impl.codec, vp9, &settings, flags), "could not be opened");
    impl.open = true;
    impl.control(VP8E_SET_CPUUSED, kCpuUsed, "refused cpu-used");
    impl.control(VP8E_SET_CQ_LEVEL, config.crf, "refused the CQ level");
    impl.control(VP8E_SET_ENABLEAUTOALTREF, 0, "refused auto-alt-ref 0");
    impl.control(VP9E_SET_ROW_MT, 0, "refused row-mt 0");
    impl.control(VP9E_SET_TILE_COLUMNS, 0, "refused tile-columns 0");
    impl.control(VP9E_SET_COLOR_SPACE,
                 config.format.matrix == YuvMatrix::Bt601 ? VPX_CS_BT_601 : VPX_CS_BT_709,
                 "refused the colour space");
    impl.control(VP9E_SET_COLOR_RANGE,
                 config.format.range == YuvRange::Full ? VPX_CR_FULL_RANGE : VPX_CR_STUDIO_RANGE,
                 "refused the colour range");
}

LibvpxSession::~LibvpxSession() = default;

std::vector<uint8_t> LibvpxSession::encodeKey(const YuvFrame& frame, bool fast) {
    if (impl_->nextPts != 0) {
        fail(Errc::Internal, "libvpx-vp9: a key frame must be the session's first frame");
    }
    return impl_->encode(frame, VPX_EFLAG_FORCE_KF, fast ? VPX_DL_REALTIME : VPX_DL_GOOD_QUALITY, true);
}

YuvFrame LibvpxSession::lastReference() const {
    Image copy(impl_->config);
    vpx_ref_frame_t reference{};
    reference.frame_type = VP8_LAST_FRAME;
    reference.img = copy.image;
    impl_->check(vpx_codec_control(&impl_->codec, VP8_COPY_REFERENCE, &reference),
                 "could not copy its reference frame");
    return copy.read(impl_->config.format);
}

void LibvpxSession::setLastReference(const YuvFrame& reconstruction) {
    Image copy(impl_->config);
    copy.fill(reconstruction);
    vpx_ref_frame_t reference{};
    reference.frame_type = VP8_LAST_FRAME;
    reference.img = copy.image;
    impl_->check(vpx_codec_control(&impl_->codec, VP8_SET_REFERENCE, &reference),
                 "could not set its reference frame");
}

YuvFrame LibvpxSession::lastReconstruction() const {
    const vpx_image_t* preview = vpx_codec_get_preview_frame(&impl_->codec);
    if (!preview) {
        fail(Errc::Unsupported, "libvpx-vp9 has no reconstruction to show");
    }
    Image copy(impl_->config);
    for (int plane = 0; plane < 3; ++plane) {
        const int rowBytes = planeWidth(copy.image, plane) * (highBitDepth(impl_->config.format) ? 2 : 1);
        for (int y = 0; y < planeHeight(copy.image, plane); ++y) {
            std::memcpy(copy.image.planes[plane] + std::ptrdiff_t(y) * copy.image.stride[plane],
                        preview->planes[plane] + std::ptrdiff_t(y) * preview->stride[plane],
                        std::size_t(rowBytes));
        }
    }
    return copy.read(impl_->config.format);
}

std::vector<uint8_t> LibvpxSession::encodePredictedFromLast(const YuvFrame& frame, bool refreshLast) {
    if (impl_->nextPts == 0) {
        fail(Errc::Internal, "libvpx-vp9: a P-frame needs a key frame first");
    }
    const vpx_enc_frame_flags_t flags =
        refreshLast ? kPredictedFromLastFlags & ~vpx_enc_frame_flags_t(VP8_EFLAG_NO_UPD_LAST)
                    : kPredictedFromLastFlags;
    return impl_->encode(frame, flags, VPX_DL_GOOD_QUALITY, false);
}

} // namespace lf::codec
