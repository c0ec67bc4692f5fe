#include "Codec/SingleIEncoder.hpp"

#include "Codec/Encoder.hpp"
#include "Codec/EncoderSession.hpp"
#include "Codec/LibvpxSession.hpp"
#include "Codec/YuvConversion.hpp"
#include "Core/Error.hpp"

#include <algorithm>

namespace lf::codec {

namespace {

constexpr int kNoAutomaticIntra = 1 << 30; // no intra frame inside any pair

// A mid-grey picture: the placeholder key frame of each VP9 P session, cheap to encode.
YuvFrame greyFrame(const YuvFormat& format, int width, int height) {
    YuvFrame frame;
    frame.width = width;
    frame.height = height;
    frame.chroma = format.chroma;
    frame.bitDepth = format.bitDepth;
    for (int plane = 0; plane < 3; ++plane) {
        const std::size_t samples =
            std::size_t(frame.planeWidth(plane)) * std::size_t(frame.planeHeight(plane));
        if (format.bitDepth > 8) {
            frame.planes16[plane].assign(samples, std::uint16_t(1u << (format.bitDepth - 1)));
        } else {
            frame.planes8[plane].assign(samples, std::uint8_t(128));
        }
    }
    return frame;
}

void requireFormat(const YuvFrame& frame, const YuvFormat& format, const std::string& what) {
    validateFrame(frame);
    if (frame.chroma != format.chroma || frame.bitDepth != format.bitDepth) {
        fail(Errc::InvalidArgument, "encoder: ", what, " is ",
             frame.chroma == ChromaFormat::Yuv444 ? "4:4:4" : "4:2:0", " ", frame.bitDepth,
             "-bit, the settings say ", format.chroma == ChromaFormat::Yuv444 ? "4:4:4" : "4:2:0", " ",
             format.bitDepth, "-bit");
    }
}

EncodedPacket makePacket(std::vector<std::uint8_t> bytes, FrameType type, std::uint32_t view) {
    EncodedPacket packet;
    packet.info.type = type;
    packet.info.view = view;
    packet.info.dependsOn = type == FrameType::Intra ? -1 : 0;
    packet.info.size = std::uint32_t(bytes.size());
    packet.bytes = std::move(bytes);
    return packet;
}

} // namespace

struct SingleIEncoder::Impl {
    EncodeSettings settings;
    YuvFormat format;
    StreamDescription description;
    EncodedPacket reference;
    YuvFrame referencePlanes; // HEVC: the first frame of every pair
    YuvFrame reconstruction;  // VP9: the reference as a decoder holds it after its key frame
    YuvFrame placeholder; // VP9: the key frame each P session starts with, then replaced by reconstruction

    EncoderConfig hevcConfig() const {
        EncoderConfig config;
        config.codec = VideoCodec::Hevc;
        config.width = description.width;
        config.height = description.height;
        config.format = format;
        config.crf = settings.crf;
        config.keyInterval = kNoAutomaticIntra;
        return config;
    }
    LibvpxConfig vp9Config() const { return {description.width, description.height, format, settings.crf}; }

    // x265 has no "do not update the reference" control: each P is the second frame of a pair (reference,
    // view) of a fresh encoder, which is deterministic, so every pair's intra frame is the stored one. With
    // `view` null, the reference alone (the stored intra frame and parameter sets).
    std::vector<EncoderOutput> encodeHevc(const YuvFrame* view,
                                          std::vector<std::uint8_t>* parameterSets) const {
        EncoderSession session(hevcConfig());
        std::vector<EncoderOutput> outputs = session.encode(referencePlanes, FrameRole::Intra);
        if (view) {
            for (EncoderOutput& output : session.encode(*view, FrameRole::Predicted)) {
                outputs.push_back(std::move(output));
            }
        }
        for (EncoderOutput& output : session.finish()) {
            outputs.push_back(std::move(output));
        }
        const std::size_t expected = view ? 2 : 1;
        if (outputs.size() != expected || !outputs[0].key || (view && outputs[1].key)) {
            fail(Errc::Unsupported, "libx265 gave ", outputs.size(),
                 " packets where a single-I pair needs an intra frame", view ? " and a predicted one" : "");
        }
        if (parameterSets) {
            *parameterSets = session.extradata();
        }
        if (view &&
            (outputs[0].bytes != reference.bytes || session.extradata() != description.codecPrivate)) {
            fail(Errc::Unsupported,
                 "libx265 encoded the reference view differently in two single-I pairs; the scheme needs a "
                 "deterministic encoder");
        }
        return outputs;
    }
};

namespace {

YuvFormat formatOf(const EncodeSettings& settings) {
    return {settings.chroma, settings.bitDepth, settings.matrix, settings.range};
}

} // namespace

SingleIEncoder::SingleIEncoder(const ImageRGBA8& reference, std::uint32_t referenceView,
                               const EncodeSettings& settings)
    : SingleIEncoder(
          rgbToYuv(reference, formatOf(checkedSettings(settings, reference.width, reference.height))),
          referenceView, settings) {}

SingleIEncoder::SingleIEncoder(const YuvFrame& referencePlanes, std::uint32_t referenceView,
                               const EncodeSettings& requested)
    : impl_(std::make_unique<Impl>()) {
    Impl& impl = *impl_;
    if (requested.scheme != Scheme::SingleI) {
        fail(Errc::InvalidArgument, "single-I encoder: the scheme must be single-i");
    }
    impl.settings = checkedSettings(requested, referencePlanes.width, referencePlanes.height);
    const EncodeSettings& s = impl.settings;
    impl.format = formatOf(s);
    requireFormat(referencePlanes, impl.format, "the reference");
    StreamDescription& d = impl.description;
    d.codec = s.codec;
    d.scheme = Scheme::SingleI;
    d.width = referencePlanes.width;
    d.height = referencePlanes.height;
    d.chroma = s.chroma;
    d.bitDepth = s.bitDepth;
    d.matrix = s.matrix;
    d.range = s.range;
    d.referenceView = referenceView;

    impl.referencePlanes = referencePlanes;
    if (s.codec == VideoCodec::Hevc) {
        // The intra frame and parameter sets of a one-frame session are those of every pair (encodeHevc
        // checks each pair against them).
        std::vector<EncoderOutput> outputs = impl.encodeHevc(nullptr, &d.codecPrivate);
        impl.reference = makePacket(std::move(outputs[0].bytes), FrameType::Intra, referenceView);
    } else {
        LibvpxSession session(impl.vp9Config());
        impl.reference = makePacket(session.encodeKey(impl.referencePlanes), FrameType::Intra, referenceView);
        impl.reconstruction = session.lastReference();
        impl.placeholder = greyFrame(impl.format, d.width, d.height);
        impl.referencePlanes = {};
    }
}

SingleIEncoder::~SingleIEncoder() = default;

const StreamDescription& SingleIEncoder::description() const {
    return impl_->description;
}

const EncodedPacket& SingleIEncoder::referencePacket() const {
    return impl_->reference;
}

EncodedPacket SingleIEncoder::encode(std::uint32_t view, const ImageRGBA8& image) {
    if (image.width != impl_->description.width || image.height != impl_->description.height) {
        fail(Errc::InvalidArgument, "encoder: view ", view, " is ", image.width, " x ", image.height,
             ", the reference is ", impl_->description.width, " x ", impl_->description.height);
    }
    return encode(view, rgbToYuv(image, impl_->format));
}

EncodedPacket SingleIEncoder::encode(std::uint32_t view, const YuvFrame& planes) {
    Impl& impl = *impl_;
    if (view == impl.description.referenceView) {
        fail(Errc::InvalidArgument, "single-I encoder: view ", view,
             " is the reference, which is the intra packet");
    }
    requireFormat(planes, impl.format, concat("view ", view));
    if (planes.width != impl.description.width || planes.height != impl.description.height) {
        fail(Errc::InvalidArgument, "encoder: view ", view, " is ", planes.width, " x ", planes.height,
             ", the reference is ", impl.description.width, " x ", impl.description.height);
    }
    if (impl.settings.codec == VideoCodec::Hevc) {
        return makePacket(std::move(impl.encodeHevc(&planes, nullptr)[1].bytes), FrameType::Predicted, view);
    }
    // A fresh encoder every time, so nothing of an earlier view's encoding (rate control, adaptive
    // thresholds, loop-filter search start) reaches this one: placeholder key frame, then the reference's
    // reconstruction put in its place, then the view.
    LibvpxSession session(impl.vp9Config());
    session.encodeKey(impl.placeholder, true);
    session.setLastReference(impl.reconstruction);
    return makePacket(session.encodePredictedFromLast(planes), FrameType::Predicted, view);
}

} // namespace lf::codec
