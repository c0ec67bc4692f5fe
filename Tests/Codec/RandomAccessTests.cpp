// Random access: every view decoded by ViewDecoder, in shuffled and repeated order, is bit-exact to a
// sequential decode of the same stream, for both codecs and every scheme.
//
// "Sequential" is a plain FFmpeg decode of standard streams, with no patching and no skipping:
//  - VP9 (every scheme) and HEVC all-intra / GOP / one-GOP: one decoder, every packet in stream order.
//  - HEVC single-I: the encoder's own 2-frame sequences, each decoded by a fresh decoder (the I-frame,
//    then the view's P), which is what libx265 encoded; the reference is the I-frame's picture.
#include "CodecFixtures.hpp"

#include "Codec/CodecNames.hpp"
#include "Codec/DecoderSession.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>

using namespace lf;
using namespace lf::codec;

namespace {

std::map<uint32_t, YuvFrame> sequentialDecode(const EncodedStream& stream) {
    std::map<uint32_t, YuvFrame> frames;
    const StreamDescription& d = stream.description;
    if (d.scheme == Scheme::SingleI && d.codec == VideoCodec::Hevc) {
        const auto& intra = stream.packets[0].bytes;
        frames[stream.packets[0].info.view] = DecoderSession(d, d.codecPrivate, {}).decode(intra);
        for (size_t i = 1; i < stream.packets.size(); ++i) {
            DecoderSession pair(d, d.codecPrivate, {});
            pair.decode(intra);
            frames[stream.packets[i].info.view] = pair.decode(stream.packets[i].bytes);
        }
        return frames;
    }
    DecoderSession session(d, d.codecPrivate, {});
    for (const EncodedPacket& packet : stream.packets) {
        frames[packet.info.view] = session.decode(packet.bytes);
    }
    return frames;
}

// Every view in a seeded shuffled order, then every view again in another order, then one view twice in
// a row and the reference (if any) in between.
std::vector<uint32_t> accessOrder(uint32_t views, uint32_t reference) {
    std::vector<uint32_t> order(views);
    for (uint32_t i = 0; i < views; ++i) {
        order[i] = i;
    }
    std::mt19937 random(1234);
    std::vector<uint32_t> result;
    for (int pass = 0; pass < 2; ++pass) {
        for (uint32_t i = views - 1; i > 0; --i) { // Fisher-Yates with our own index draw
            std::swap(order[i], order[random() % (i + 1)]);
        }
        result.insert(result.end(), order.begin(), order.end());
    }
    result.insert(result.end(), {3, 3, reference, 3, views - 1, 0});
    return result;
}

struct SchemeCase {
    Scheme scheme;
    int gopLength;
};

} // namespace

TEST_CASE("Random access decoding is bit-exact to sequential decoding for every view", "[codec]") {
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    const SchemeCase schemeCase = GENERATE(SchemeCase{Scheme::SingleI, 0}, SchemeCase{Scheme::AllIntra, 0},
                                           SchemeCase{Scheme::Gop, 4}, SchemeCase{Scheme::OneGop, 0});
    EncodeSettings settings;
    settings.codec = codec;
    settings.scheme = schemeCase.scheme;
    settings.gopLength = schemeCase.gopLength;
    INFO(codecName(codec) << " " << schemeLabel(schemeCase.scheme, schemeCase.gopLength));

    const EncodedStream stream = test::encodeTestGrid(settings);
    REQUIRE(stream.packets.size() == test::codecViews().size());
    const std::map<uint32_t, YuvFrame> sequential = sequentialDecode(stream);
    REQUIRE(sequential.size() == test::codecViews().size());

    const auto decoder = test::makeDecoder(stream);
    const uint32_t views = uint32_t(test::codecViews().size());
    const uint32_t reference = schemeCase.scheme == Scheme::SingleI ? stream.description.referenceView : 0;
    const std::vector<uint32_t> order = accessOrder(views, reference);
    for (const uint32_t view : order) {
        INFO("view " << view);
        const YuvFrame frame = decoder->decode(view);
        REQUIRE(test::samePlanes(frame, sequential.at(view)));
    }
    // Decoded quality: the default CRF keeps these small, busy synthetic views above a sane floor (HEVC
    // crf 28 gives 29-30 dB on them, VP9 crf 32 more).
    double worst = 1e9;
    for (uint32_t view = 0; view < views; ++view) {
        worst = std::min(worst, test::psnrRgb(test::toRgb(sequential.at(view), stream.description),
                                              test::codecViews()[view]));
    }
    CHECK(worst > 27.0);
    if (schemeCase.scheme == Scheme::SingleI) {
        // The reference once, then one packet per request of another view.
        const auto others =
            std::count_if(order.begin(), order.end(), [&](uint32_t v) { return v != reference; });
        CHECK(decoder->packetsDecoded() == uint64_t(1 + others));
        CHECK(decoder->referenceBytes() == sequential.at(reference).byteSize());
    }
    if (schemeCase.scheme == Scheme::AllIntra) {
        CHECK(decoder->packetsDecoded() == order.size());
    }
}
