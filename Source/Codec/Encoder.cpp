#include "Codec/Encoder.hpp"

#include "Codec/EncoderSession.hpp"
#include "Codec/SingleIEncoder.hpp"
#include "Core/Error.hpp"

#include <algorithm>

namespace lf::codec {

namespace {

constexpr int kOneGopInterval = 1 << 30; // no automatic intra frame within any grid

struct Plan {
    EncodeSettings settings;
    uint32_t reference = 0;
    int width = 0;
    int height = 0;
};

Plan validate(const std::vector<ImageRGBA8>& views, int columns, int rows, const EncodeSettings& settings) {
    if (columns <= 0 || rows <= 0 || views.size() != size_t(columns) * size_t(rows)) {
        fail(Errc::InvalidArgument, "encoder needs columns x rows views: got ", views.size(), " views for a ",
             columns, " x ", rows, " grid");
    }
    Plan plan;
    plan.width = views[0].width;
    plan.height = views[0].height;
    for (size_t i = 0; i < views.size(); ++i) {
        if (views[i].width != plan.width || views[i].height != plan.height) {
            fail(Errc::InvalidArgument, "encoder: view ", i, " is ", views[i].width, " x ", views[i].height,
                 ", view 0 is ", plan.width, " x ", plan.height);
        }
    }
    plan.settings = checkedSettings(settings, plan.width, plan.height);
    plan.reference = defaultReferenceView(columns, rows);
    if (settings.referenceView) {
        if (*settings.referenceView < 0 || size_t(*settings.referenceView) >= views.size()) {
            fail(Errc::InvalidArgument, "encoder: reference view ", *settings.referenceView,
                 " is outside the ", views.size(), " views");
        }
        plan.reference = uint32_t(*settings.referenceView);
    }
    return plan;
}

EncoderConfig configFor(const Plan& plan, int keyInterval) {
    EncoderConfig config;
    config.codec = plan.settings.codec;
    config.width = plan.width;
    config.height = plan.height;
    config.format = {plan.settings.chroma, plan.settings.bitDepth, plan.settings.matrix, plan.settings.range};
    config.crf = plan.settings.crf;
    config.keyInterval = keyInterval;
    return config;
}

StreamDescription describe(const Plan& plan) {
    StreamDescription d;
    d.codec = plan.settings.codec;
    d.scheme = plan.settings.scheme;
    d.width = plan.width;
    d.height = plan.height;
    d.chroma = plan.settings.chroma;
    d.bitDepth = plan.settings.bitDepth;
    d.matrix = plan.settings.matrix;
    d.range = plan.settings.range;
    d.referenceView = plan.settings.scheme == Scheme::SingleI ? plan.reference : 0;
    d.gopLength = plan.settings.scheme == Scheme::Gop ? uint32_t(plan.settings.gopLength) : 0;
    return d;
}

EncodedPacket makePacket(EncoderOutput&& output, FrameType type, uint32_t view, int32_t dependsOn) {
    EncodedPacket packet;
    packet.info.type = type;
    packet.info.view = view;
    packet.info.dependsOn = dependsOn;
    packet.bytes = std::move(output.bytes);
    packet.info.size = uint32_t(packet.bytes.size());
    return packet;
}

void requireFrameType(const EncoderOutput& output, FrameType expected, uint32_t view, const char* encoder) {
    if (output.key != (expected == FrameType::Intra)) {
        fail(Errc::Unsupported, encoder, " made view ", view, " ", output.key ? "an intra" : "a predicted",
             " frame where the scheme needs ", expected == FrameType::Intra ? "an intra" : "a predicted",
             " frame");
    }
}

// Sequential schemes: the views in grid order through one encoder, an intra frame every `interval`
// frames (1: all-intra). Each P depends on the packet before it.
EncodedStream encodeSequence(const std::vector<ImageRGBA8>& views, const Plan& plan, int interval,
                             const ProgressCallback& progress) {
    EncoderSession session(configFor(plan, std::min(interval, kOneGopInterval)));
    const YuvFormat format{plan.settings.chroma, plan.settings.bitDepth, plan.settings.matrix,
                           plan.settings.range};
    std::vector<EncoderOutput> outputs;
    for (size_t i = 0; i < views.size(); ++i) {
        const bool intra = i % size_t(interval) == 0;
        for (EncoderOutput& output :
             session.encode(rgbToYuv(views[i], format), intra ? FrameRole::Intra : FrameRole::Predicted)) {
            outputs.push_back(std::move(output));
        }
        reportProgress(progress, int(i + 1), int(views.size()));
    }
    for (EncoderOutput& output : session.finish()) {
        outputs.push_back(std::move(output));
    }
    if (outputs.size() != views.size()) {
        fail(Errc::Unsupported, encoderName(plan.settings.codec), " gave ", outputs.size(), " packets for ",
             views.size(), " views");
    }
    EncodedStream stream;
    stream.description = describe(plan);
    stream.description.codecPrivate = session.extradata();
    for (size_t i = 0; i < outputs.size(); ++i) {
        const bool intra = i % size_t(interval) == 0;
        const FrameType type = intra ? FrameType::Intra : FrameType::Predicted;
        requireFrameType(outputs[i], type, uint32_t(i), encoderName(plan.settings.codec));
        stream.packets.push_back(
            makePacket(std::move(outputs[i]), type, uint32_t(i), intra ? -1 : int32_t(i) - 1));
    }
    return stream;
}

// Single-I, view by view (SingleIEncoder.hpp): every P depends on the reference, its view and the settings.
EncodedStream encodeSingleI(const std::vector<ImageRGBA8>& views, const Plan& plan,
                            const ProgressCallback& progress) {
    SingleIEncoder encoder(views[plan.reference], plan.reference, plan.settings);
    EncodedStream stream;
    stream.description = encoder.description();
    stream.packets.push_back(encoder.referencePacket());
    reportProgress(progress, 1, int(views.size()));
    for (uint32_t view = 0; view < views.size(); ++view) {
        if (view != plan.reference) {
            stream.packets.push_back(encoder.encode(view, views[view]));
            reportProgress(progress, int(stream.packets.size()), int(views.size()));
        }
    }
    return stream;
}

} // namespace

uint32_t defaultReferenceView(int columns, int rows) {
    return uint32_t((rows / 2) * columns + columns / 2);
}

EncodeSettings checkedSettings(const EncodeSettings& settings, int width, int height) {
    if (width <= 0 || height <= 0) {
        fail(Errc::InvalidArgument, "encoder: the views are empty");
    }
    if (settings.chroma == ChromaFormat::Yuv420 && (width % 2 != 0 || height % 2 != 0)) {
        fail(Errc::InvalidArgument, "encoder: 4:2:0 needs an even view size, not ", width, " x ", height);
    }
    if (settings.bitDepth != 8 && settings.bitDepth != 10) {
        fail(Errc::InvalidArgument, "encoder: bit depth ", settings.bitDepth, " is not supported (8 or 10)");
    }
    if (settings.crf < 0 || settings.crf > maxCrf(settings.codec)) {
        fail(Errc::InvalidArgument, "encoder: crf ", settings.crf, " is out of range for ",
             encoderName(settings.codec), " (0 = default, 1..", maxCrf(settings.codec), ")");
    }
    if (settings.scheme == Scheme::Gop && settings.gopLength < 1) {
        fail(Errc::InvalidArgument, "encoder: GOP length ", settings.gopLength, " must be at least 1");
    }
    EncodeSettings checked = settings;
    checked.crf = resolvedCrf(settings);
    return checked;
}

int resolvedCrf(const EncodeSettings& settings) {
    if (settings.crf != 0) {
        return settings.crf;
    }
    return settings.codec == VideoCodec::Hevc ? kDefaultHevcCrf : kDefaultVp9Crf;
}

EncodedStream encodeViews(const std::vector<ImageRGBA8>& views, int columns, int rows,
                          const EncodeSettings& settings, const ProgressCallback& progress) {
    const Plan plan = validate(views, columns, rows, settings);
    switch (settings.scheme) {
    case Scheme::SingleI:
        return encodeSingleI(views, plan, progress);
    case Scheme::AllIntra:
        return encodeSequence(views, plan, 1, progress);
    case Scheme::Gop:
        return encodeSequence(views, plan, settings.gopLength, progress);
    case Scheme::OneGop:
        return encodeSequence(views, plan, kOneGopInterval, progress);
    }
    fail(Errc::InvalidArgument, "encoder: unknown scheme ", int(settings.scheme));
}

} // namespace lf::codec
