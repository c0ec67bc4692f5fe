#include "Codec/ViewDecoder.hpp"

#include "Codec/CodecNames.hpp"
#include "Codec/DecoderSession.hpp"
#include "Codec/HevcSingleIPatcher.hpp"
#include "Core/Error.hpp"

#include <optional>

namespace lf::codec {

namespace {

// Checks that the packet list has the shape its scheme promises, so decode() can follow dependsOn
// without further checks. Returns the packet of each view (-1: none).
std::vector<int32_t> indexViews(const StreamDescription& d, std::span<const PacketInfo> packets) {
    if (packets.empty()) {
        fail(Errc::BadAsset, "stream holds no packets");
    }
    uint32_t maxView = 0;
    for (const PacketInfo& p : packets) {
        maxView = std::max(maxView, p.view);
    }
    if (maxView >= (1u << 20)) {
        fail(Errc::BadAsset, "stream names view ", maxView, ", beyond any grid");
    }
    std::vector<int32_t> packetOfView(size_t(maxView) + 1, -1);
    for (size_t i = 0; i < packets.size(); ++i) {
        const PacketInfo& p = packets[i];
        const bool intra = p.type == FrameType::Intra;
        if (p.type != FrameType::Intra && p.type != FrameType::Predicted) {
            fail(Errc::BadAsset, "packet ", i, " has an unknown frame type ", int(p.type));
        }
        if (intra != (p.dependsOn == -1)) {
            fail(Errc::BadAsset, "packet ", i,
                 ": an intra packet depends on nothing and a predicted one on an earlier packet "
                 "(type ",
                 intra ? "intra" : "predicted", ", depends on ", p.dependsOn, ")");
        }
        int32_t expected = -1;
        bool expectIntra = false;
        switch (d.scheme) {
        case Scheme::SingleI:
            expectIntra = i == 0;
            expected = 0;
            break;
        case Scheme::AllIntra:
            expectIntra = true;
            break;
        case Scheme::Gop:
        case Scheme::OneGop:
            expectIntra = i == 0 || intra;
            expected = int32_t(i) - 1;
            break;
        }
        if (intra != expectIntra || (!intra && p.dependsOn != expected)) {
            fail(Errc::BadAsset, "packet ", i, " (view ", p.view, ") does not fit the ", int(d.scheme),
                 " scheme: ", intra ? "intra" : "predicted", ", depends on ", p.dependsOn);
        }
        if (p.time != 0) {
            continue; // time frames are reserved; the decoder serves time 0
        }
        if (packetOfView[p.view] != -1) {
            fail(Errc::BadAsset, "packets ", packetOfView[p.view], " and ", i, " both hold view ", p.view);
        }
        packetOfView[p.view] = int32_t(i);
    }
    if (d.scheme == Scheme::SingleI && packets[0].view != d.referenceView) {
        fail(Errc::BadAsset, "single-I stream's intra packet holds view ", packets[0].view,
             ", the stream's reference is view ", d.referenceView);
    }
    return packetOfView;
}

} // namespace

struct ViewDecoder::Impl {
    StreamDescription description;
    std::vector<PacketInfo> packets;
    PacketFetcher fetch;
    DecoderOptions options;
    std::vector<int32_t> packetOfView;
    std::optional<hevc::SingleIPatcher> patcher; // HEVC single-I only
    std::unique_ptr<DecoderSession> session;
    bool hardware = false;
    uint64_t decodedPackets = 0;

    // Single-I: the decoded reference, kept; the POC the next P is decoded as (1, 2, 1, ...).
    std::optional<YuvFrame> reference;
    int nextPoc = 1;
    // GOP schemes: the packet the session decoded last and its picture.
    int32_t lastPacket = -1;

    DecoderSession& ensureSession() {
        if (!session) {
            const std::vector<uint8_t>& extradata =
                patcher ? patcher->decoderParameterSets() : description.codecPrivate;
            session = std::make_unique<DecoderSession>(description, extradata, options);
            hardware = session->usingHardware();
        }
        return *session;
    }

    std::vector<uint8_t> packet(int32_t index) {
        std::vector<uint8_t> bytes = fetch(uint32_t(index));
        if (bytes.empty()) {
            fail(Errc::BadAsset, "packet ", index, " is empty");
        }
        const uint32_t expected = packets[size_t(index)].size;
        if (expected != 0 && bytes.size() != expected) {
            fail(Errc::BadAsset, "packet ", index, " (view ", packets[size_t(index)].view, ") holds ",
                 bytes.size(), " bytes, the stream recorded ", expected,
                 bytes.size() < expected ? " (truncated)" : "");
        }
        return bytes;
    }

    YuvFrame send(const std::vector<uint8_t>& bytes) {
        ++decodedPackets;
        return ensureSession().decode(bytes);
    }

    void reset() {
        session.reset();
        reference.reset();
        nextPoc = 1;
        lastPacket = -1;
    }

    YuvFrame decodeSingleI(uint32_t view, int32_t target) {
        if (!reference) {
            const std::vector<uint8_t> bytes = packet(0);
            reference = send(patcher ? patcher->patchIntra(bytes) : bytes);
            nextPoc = 1;
        }
        if (view == description.referenceView) {
            return *reference;
        }
        std::vector<uint8_t> bytes = packet(target);
        if (patcher) {
            bytes = patcher->patchPredicted(bytes, nextPoc);
            nextPoc = 3 - nextPoc;
        }
        return send(bytes);
    }

    YuvFrame decodeFromGopStart(int32_t target) {
        int32_t start = target;
        while (packets[size_t(start)].dependsOn >= 0) {
            start = packets[size_t(start)].dependsOn;
        }
        // Continue from the last decoded packet when it lies before the target in the same GOP; otherwise
        // the GOP's intra frame resets the decoder.
        const int32_t from = (session && lastPacket >= start && lastPacket < target) ? lastPacket + 1 : start;
        lastPacket = -1;
        YuvFrame frame;
        for (int32_t index = from; index <= target; ++index) {
            frame = send(packet(index));
        }
        lastPacket = target;
        return frame;
    }
};

ViewDecoder::ViewDecoder(const StreamDescription& description, std::span<const PacketInfo> packets,
                         PacketFetcher fetch, const DecoderOptions& options)
    : impl_(std::make_unique<Impl>()) {
    if (!fetch) {
        fail(Errc::InvalidArgument, "view decoder needs a packet fetcher");
    }
    validateStreamDescription(description);
    impl_->description = description;
    impl_->packets.assign(packets.begin(), packets.end());
    impl_->fetch = std::move(fetch);
    impl_->options = options;
    impl_->packetOfView = indexViews(description, packets);
    if (description.codec == VideoCodec::Hevc && description.scheme == Scheme::SingleI) {
        if (description.codecPrivate.empty()) {
            fail(Errc::BadAsset, "HEVC single-I stream has no parameter sets (codecPrivate is empty)");
        }
        impl_->patcher.emplace(description.codecPrivate);
    }
}

ViewDecoder::~ViewDecoder() = default;

YuvFrame ViewDecoder::decode(uint32_t view) {
    Impl& impl = *impl_;
    if (view >= impl.packetOfView.size() || impl.packetOfView[view] < 0) {
        fail(Errc::BadAsset, "view ", view, " has no packet in the stream (", impl.packetOfView.size(),
             " views)");
    }
    const int32_t target = impl.packetOfView[view];
    try {
        switch (impl.description.scheme) {
        case Scheme::SingleI:
            return impl.decodeSingleI(view, target);
        case Scheme::AllIntra:
            return impl.send(impl.packet(target));
        case Scheme::Gop:
        case Scheme::OneGop:
            return impl.decodeFromGopStart(target);
        }
        fail(Errc::BadAsset, "unknown scheme ", int(impl.description.scheme));
    } catch (...) {
        // A failed decode may leave FFmpeg's state anywhere: start again from an intra frame next time.
        impl.reset();
        throw;
    }
}

bool ViewDecoder::usingHardware() const {
    return impl_->hardware;
}

size_t ViewDecoder::referenceBytes() const {
    return impl_->reference ? impl_->reference->byteSize() : 0;
}

uint64_t ViewDecoder::packetsDecoded() const {
    return impl_->decodedPackets;
}

} // namespace lf::codec
