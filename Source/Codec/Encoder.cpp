#include "Codec/Encoder.hpp"

#include "Codec/EncoderSession.hpp"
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
        fail("encoder needs columns x rows views: got ", views.size(), " views for a ", columns, " x ", rows,
             " grid");
    }
    Plan plan;
    plan.settings = settings;
    plan.width = views[0].width;
    plan.height = views[0].height;
    if (plan.width <= 0 || plan.height <= 0) {
        fail("encoder: view 0 is empty");
    }
    for (size_t i = 0; i < views.size(); ++i) {
        if (views[i].width != plan.width || views[i].height != plan.height) {
            fail("encoder: view ", i, " is ", views[i].width, " x ", views[i].height, ", view 0 is ",
                 plan.width, " x ", plan.height);
        }
    }
    if (settings.chroma == ChromaFormat::Yuv420 && (plan.width % 2 != 0 || plan.height % 2 != 0)) {
        fail("encoder: 4:2:0 needs an even view size, not ", plan.width, " x ", plan.height);
    }
    if (settings.bitDepth != 8 && settings.bitDepth != 10) {
        fail("encoder: bit depth ", settings.bitDepth, " is not supported (8 or 10)");
    }
    if (settings.crf < 0 || settings.crf > maxCrf(settings.codec)) {
        fail("encoder: crf ", settings.crf, " is out of range for ", encoderName(settings.codec),
             " (0 = default, 1..", maxCrf(settings.codec), ")");
    }
    plan.settings.crf = resolvedCrf(settings);
    if (settings.scheme == Scheme::Gop && settings.gopLength < 1) {
        fail("encoder: GOP length ", settings.gopLength, " must be at least 1");
    }
    plan.reference = defaultReferenceView(columns, rows);
    if (settings.referenceView) {
        if (*settings.referenceView < 0 || size_t(*settings.referenceView) >= views.size()) {
            fail("encoder: reference view ", *settings.referenceView, " is outside the ", views.size(),
                 " views");
        }
        plan.reference = uint32_t(*settings.referenceView);
    }
    return plan;
}

EncoderConfig configFor(const Plan& plan, int keyInterval, bool errorResilient) {
    EncoderConfig config;
    config.codec = plan.settings.codec;
    config.width = plan.width;
    config.height = plan.height;
    config.format = {plan.settings.chroma, plan.settings.bitDepth, plan.settings.matrix, plan.settings.range};
    config.crf = plan.settings.crf;
    config.keyInterval = keyInterval;
    config.errorResilient = errorResilient;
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
        fail(encoder, " made view ", view, " ", output.key ? "an intra" : "a predicted",
             " frame where the scheme needs ", expected == FrameType::Intra ? "an intra" : "a predicted",
             " frame");
    }
}

// Sequential schemes: the views in grid order through one encoder, an intra frame every `interval`
// frames (1: all-intra). Each P depends on the packet before it.
EncodedStream encodeSequence(const std::vector<ImageRGBA8>& views, const Plan& plan, int interval,
                             const ProgressCallback& progress) {
    EncoderSession session(configFor(plan, std::min(interval, kOneGopInterval), false));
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
        fail(encoderName(plan.settings.codec), " gave ", outputs.size(), " packets for ", views.size(),
             " views");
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

// VP9 single-I: one encoder; the reference first as the key frame, then every other view with flags that
// forbid updating any reference slot, in error-resilient mode. Every P then predicts from the key frame
// alone and leaves the decoder's state as the key frame left it.
EncodedStream encodeSingleIVp9(const std::vector<ImageRGBA8>& views, const Plan& plan,
                               const ProgressCallback& progress) {
    EncoderSession session(configFor(plan, kOneGopInterval, true));
    const YuvFormat format{plan.settings.chroma, plan.settings.bitDepth, plan.settings.matrix,
                           plan.settings.range};
    std::vector<EncoderOutput> outputs =
        session.encode(rgbToYuv(views[plan.reference], format), FrameRole::Intra);
    std::vector<uint32_t> order{plan.reference};
    int done = 1;
    reportProgress(progress, done, int(views.size()));
    for (uint32_t view = 0; view < views.size(); ++view) {
        if (view == plan.reference) {
            continue;
        }
        for (EncoderOutput& output :
             session.encode(rgbToYuv(views[view], format), FrameRole::PredictedFromKey)) {
            outputs.push_back(std::move(output));
        }
        order.push_back(view);
        reportProgress(progress, ++done, int(views.size()));
    }
    for (EncoderOutput& output : session.finish()) {
        outputs.push_back(std::move(output));
    }
    if (outputs.size() != views.size()) {
        fail("libvpx-vp9 gave ", outputs.size(), " packets for ", views.size(), " views");
    }
    EncodedStream stream;
    stream.description = describe(plan);
    for (size_t i = 0; i < outputs.size(); ++i) {
        const FrameType type = i == 0 ? FrameType::Intra : FrameType::Predicted;
        requireFrameType(outputs[i], type, order[i], "libvpx-vp9");
        stream.packets.push_back(makePacket(std::move(outputs[i]), type, order[i], i == 0 ? -1 : 0));
    }
    return stream;
}

// HEVC single-I: every other view as a 2-frame sequence (reference, view) of a fresh encoder. The
// encoder is deterministic, so every pair's I-frame is the same bytes: keep it once, and each pair's P.
// ViewDecoder patches the P slices so FFmpeg decodes them after that one I (HevcSingleIPatcher.hpp).
EncodedStream encodeSingleIHevc(const std::vector<ImageRGBA8>& views, const Plan& plan,
                                const ProgressCallback& progress) {
    const EncoderConfig config = configFor(plan, kOneGopInterval, false);
    const YuvFormat format{plan.settings.chroma, plan.settings.bitDepth, plan.settings.matrix,
                           plan.settings.range};
    const YuvFrame reference = rgbToYuv(views[plan.reference], format);
    EncodedStream stream;
    stream.description = describe(plan);

    auto encodePair = [&](const YuvFrame* view) {
        EncoderSession session(config);
        std::vector<EncoderOutput> outputs = session.encode(reference, FrameRole::Intra);
        if (view) {
            for (EncoderOutput& output : session.encode(*view, FrameRole::Predicted)) {
                outputs.push_back(std::move(output));
            }
        }
        for (EncoderOutput& output : session.finish()) {
            outputs.push_back(std::move(output));
        }
        if (outputs.size() != (view ? 2u : 1u)) {
            fail("libx265 gave ", outputs.size(), " packets for a single-I pair");
        }
        const std::vector<uint8_t> extradata = session.extradata();
        if (stream.packets.empty()) {
            stream.description.codecPrivate = extradata;
            requireFrameType(outputs[0], FrameType::Intra, plan.reference, "libx265");
            stream.packets.push_back(makePacket(std::move(outputs[0]), FrameType::Intra, plan.reference, -1));
        } else if (outputs[0].bytes != stream.packets[0].bytes ||
                   extradata != stream.description.codecPrivate) {
            fail("libx265 encoded the reference view differently in two single-I pairs; the scheme needs a "
                 "deterministic encoder");
        }
        outputs.erase(outputs.begin());
        return outputs;
    };

    if (views.size() == 1) {
        encodePair(nullptr);
        reportProgress(progress, 1, 1);
        return stream;
    }
    int done = 1;
    for (uint32_t view = 0; view < views.size(); ++view) {
        if (view == plan.reference) {
            continue;
        }
        const YuvFrame frame = rgbToYuv(views[view], format);
        std::vector<EncoderOutput> outputs = encodePair(&frame);
        requireFrameType(outputs[0], FrameType::Predicted, view, "libx265");
        stream.packets.push_back(makePacket(std::move(outputs[0]), FrameType::Predicted, view, 0));
        reportProgress(progress, ++done, int(views.size()));
    }
    return stream;
}

} // namespace

uint32_t defaultReferenceView(int columns, int rows) {
    return uint32_t((rows / 2) * columns + columns / 2);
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
        return settings.codec == VideoCodec::Hevc ? encodeSingleIHevc(views, plan, progress)
                                                  : encodeSingleIVp9(views, plan, progress);
    case Scheme::AllIntra:
        return encodeSequence(views, plan, 1, progress);
    case Scheme::Gop:
        return encodeSequence(views, plan, settings.gopLength, progress);
    case Scheme::OneGop:
        return encodeSequence(views, plan, kOneGopInterval, progress);
    }
    fail("encoder: unknown scheme ", int(settings.scheme));
}

} // namespace lf::codec
