// The encoder: deterministic bytes, the packet layout of each scheme, 4:4:4 and 10-bit where the FFmpeg
// build's encoders allow them, and bad settings.
#include "CodecFixtures.hpp"

#include "Codec/CodecNames.hpp"
#include "Codec/EncoderSession.hpp"
#include "Codec/LibvpxSession.hpp"
#include "Codec/SingleIEncoder.hpp"
#include "Core/Error.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace lf;
using namespace lf::codec;

namespace {

size_t streamBytes(const EncodedStream& stream) {
    size_t bytes = stream.description.codecPrivate.size();
    for (const auto& packet : stream.packets) {
        bytes += packet.bytes.size();
    }
    return bytes;
}

// Leaves garbage in freed heap memory, so an encoder that reads memory it never wrote (libx265 with
// 64 x 64 CTUs does) gives different bytes afterwards.
void dirtyTheHeap(int seed) {
    std::vector<std::vector<uint8_t>> blocks;
    for (int i = 0; i < 100; ++i) {
        blocks.emplace_back(size_t(4096 + (i * 7919 + seed * 104729) % 200000), uint8_t(0xA5 ^ (i + seed)));
    }
}

} // namespace

TEST_CASE("The same views and settings give the same bytes", "[codec][encoder]") {
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    const Scheme scheme = GENERATE(Scheme::SingleI, Scheme::Gop);
    EncodeSettings settings;
    settings.codec = codec;
    settings.scheme = scheme;
    settings.gopLength = 6;
    INFO(codecName(codec) << " " << schemeName(scheme));
    const EncodedStream first = test::encodeTestGrid(settings);
    dirtyTheHeap(1);
    test::encodeTestGrid(EncodeSettings{}); // the other codec's state in between must not matter either
    dirtyTheHeap(2);
    const EncodedStream second = test::encodeTestGrid(settings);
    REQUIRE(first.packets.size() == second.packets.size());
    CHECK(first.description.codecPrivate == second.description.codecPrivate);
    for (size_t i = 0; i < first.packets.size(); ++i) {
        REQUIRE(first.packets[i].bytes == second.packets[i].bytes);
        REQUIRE(first.packets[i].info.view == second.packets[i].info.view);
    }
    // A different quality gives different bytes (the comparison above can fail).
    settings.crf = resolvedCrf(settings) + 6;
    const EncodedStream other = test::encodeTestGrid(settings);
    CHECK(streamBytes(other) < streamBytes(first));
}

TEST_CASE("Single-I puts the centre view first as the only intra frame", "[codec][encoder]") {
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    EncodeSettings settings;
    settings.codec = codec;
    const EncodedStream stream = test::encodeTestGrid(settings);
    const uint32_t centre = 2 * 5 + 2;
    CHECK(defaultReferenceView(5, 5) == centre);
    CHECK(defaultReferenceView(4, 3) == 1 * 4 + 2);
    CHECK(stream.description.referenceView == centre);
    CHECK(stream.description.scheme == Scheme::SingleI);
    CHECK(stream.description.codecPrivate.empty() == (codec == VideoCodec::Vp9));
    REQUIRE(stream.packets.size() == 25);
    CHECK(stream.packets[0].info.view == centre);
    CHECK(stream.packets[0].info.type == FrameType::Intra);
    CHECK(stream.packets[0].info.dependsOn == -1);
    uint32_t expectedView = 0;
    for (size_t i = 1; i < stream.packets.size(); ++i, ++expectedView) {
        expectedView += expectedView == centre ? 1 : 0;
        CHECK(stream.packets[i].info.view == expectedView);
        CHECK(stream.packets[i].info.type == FrameType::Predicted);
        CHECK(stream.packets[i].info.dependsOn == 0);
    }

    // An all-intra stream of the same views is larger: the P-frames predict from the reference.
    settings.scheme = Scheme::AllIntra;
    const EncodedStream intra = test::encodeTestGrid(settings);
    CHECK(streamBytes(intra) > streamBytes(stream));

    // A chosen reference.
    settings.scheme = Scheme::SingleI;
    settings.referenceView = 0;
    const EncodedStream corner = test::encodeTestGrid(settings);
    CHECK(corner.description.referenceView == 0);
    CHECK(corner.packets[0].info.view == 0);
    const auto decoder = test::makeDecoder(corner);
    CHECK(test::psnrRgb(test::toRgb(decoder->decode(24), corner.description), test::codecViews()[24]) > 27.0);
}

TEST_CASE("A single-I P packet depends on the reference, its view and the settings only",
          "[codec][encoder]") {
    // What sharded cooks rely on: whichever views an encoder saw before, and in whatever order, a view's
    // packet is the same bytes. With one libvpx session for the whole grid this failed (rate control and
    // adaptive search state carried from one P to the next).
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    const auto chroma = GENERATE(ChromaFormat::Yuv420, ChromaFormat::Yuv444);
    EncodeSettings settings;
    settings.codec = codec;
    settings.chroma = chroma;
    INFO(codecName(codec) << " " << chromaName(chroma));
    const EncodedStream whole = test::encodeTestGrid(settings);
    const auto& views = test::codecViews();
    const uint32_t reference = whole.description.referenceView;
    SingleIEncoder alone(views[reference], reference, settings);
    CHECK(alone.referencePacket().bytes == whole.packets[0].bytes);
    CHECK(alone.description().codecPrivate == whole.description.codecPrivate);
    // Packet i + 1 holds view i (or i + 1 past the reference); a few, backwards, skipping most.
    for (const uint32_t view : {24u, 13u, 3u, 0u}) {
        const auto packet = std::find_if(whole.packets.begin(), whole.packets.end(),
                                         [view](const EncodedPacket& p) { return p.info.view == view; });
        REQUIRE(packet != whole.packets.end());
        const EncodedPacket again = alone.encode(view, views[view]);
        CHECK(again.bytes == packet->bytes);
        CHECK(again.info.dependsOn == 0);
        CHECK(again.info.type == FrameType::Predicted);
    }
    CHECK_THROWS_WITH(alone.encode(reference, views[reference]), Catch::Contains("is the reference"));
}

TEST_CASE("A VP9 P encoded against a set reference decodes to the encoder's own reconstruction",
          "[codec][encoder]") {
    // The single-I protocol (docs/codec.md): the reference's key frame and reconstruction from one session;
    // each P from a fresh session whose LAST slot is set to that reconstruction after a placeholder key
    // frame. FFmpeg, decoding the stored key frame and then the P, must give exactly what the encoder
    // reconstructed, or the views would drift. (The P refreshes LAST here, so libvpx loop-filters its
    // reconstruction as a decoder does; the stored P-frames refresh nothing, and a fresh decoder per view
    // keeps that aside.)
    struct Case {
        int width, height;
        ChromaFormat chroma;
        int bitDepth;
    };
    const Case c = GENERATE(Case{48, 48, ChromaFormat::Yuv420, 8}, Case{52, 36, ChromaFormat::Yuv420, 8},
                            Case{66, 34, ChromaFormat::Yuv444, 8}, Case{40, 24, ChromaFormat::Yuv420, 10});
    INFO(c.width << " x " << c.height << " " << chromaName(c.chroma) << " " << c.bitDepth << "-bit");
    const GridMetadata grid = test::smallGrid(3, 3, c.width, c.height);
    const LightField lightField = makeSyntheticLightField(layeredScene(c.width, c.height), grid);
    const YuvFormat format{c.chroma, c.bitDepth, YuvMatrix::Bt709, YuvRange::Limited};
    const LibvpxConfig config{c.width, c.height, format, 32};
    LibvpxSession first(config);
    const std::vector<uint8_t> key = first.encodeKey(rgbToYuv(lightField.views[4], format));
    const YuvFrame reconstruction = first.lastReference();
    for (const uint32_t view : {0u, 8u}) {
        LibvpxSession session(config);
        session.encodeKey(rgbToYuv(lightField.views[1], format), true); // any picture of the right size
        session.setLastReference(reconstruction);
        const std::vector<uint8_t> p =
            session.encodePredictedFromLast(rgbToYuv(lightField.views[view], format), true);
        EncodedStream stream;
        stream.description.width = c.width;
        stream.description.height = c.height;
        stream.description.chroma = c.chroma;
        stream.description.bitDepth = c.bitDepth;
        stream.description.referenceView = 4;
        stream.packets.push_back({{FrameType::Intra, 4, 0, -1, uint32_t(key.size())}, key});
        stream.packets.push_back({{FrameType::Predicted, view, 0, 0, uint32_t(p.size())}, p});
        const auto decoder = test::makeDecoder(stream);
        const YuvFrame decodedKey = decoder->decode(4);
        const YuvFrame decoded = decoder->decode(view);
        const YuvFrame own = session.lastReconstruction();
        for (int plane = 0; plane < 3; ++plane) {
            CHECK(decodedKey.planes8[plane] == reconstruction.planes8[plane]);
            CHECK(decodedKey.planes16[plane] == reconstruction.planes16[plane]);
            CHECK(decoded.planes8[plane] == own.planes8[plane]);
            CHECK(decoded.planes16[plane] == own.planes16[plane]);
        }
        CHECK(test::psnrRgb(test::toRgb(decoded, stream.description), lightField.views[view]) >
              25.0); // not garbage (a wrong reference gives 10-15 dB)
    }
}

TEST_CASE("GOP schemes place intra frames every N views in grid order", "[codec][encoder]") {
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    EncodeSettings settings;
    settings.codec = codec;
    settings.scheme = Scheme::Gop;
    settings.gopLength = 7;
    const EncodedStream gop = test::encodeTestGrid(settings);
    CHECK(gop.description.gopLength == 7);
    for (size_t i = 0; i < gop.packets.size(); ++i) {
        CHECK(gop.packets[i].info.view == i);
        CHECK((gop.packets[i].info.type == FrameType::Intra) == (i % 7 == 0));
        CHECK(gop.packets[i].info.dependsOn == (i % 7 == 0 ? -1 : int32_t(i) - 1));
    }
    settings.scheme = Scheme::OneGop;
    const EncodedStream one = test::encodeTestGrid(settings);
    for (size_t i = 0; i < one.packets.size(); ++i) {
        CHECK((one.packets[i].info.type == FrameType::Intra) == (i == 0));
    }
    settings.scheme = Scheme::AllIntra;
    for (const auto& packet : test::encodeTestGrid(settings).packets) {
        CHECK(packet.info.type == FrameType::Intra);
    }
}

TEST_CASE("4:4:4 and 10-bit encode and decode where the encoder build allows them", "[codec][encoder]") {
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    struct Format {
        ChromaFormat chroma;
        int bitDepth;
    };
    const Format format = GENERATE(Format{ChromaFormat::Yuv444, 8}, Format{ChromaFormat::Yuv420, 10},
                                   Format{ChromaFormat::Yuv444, 10});
    EncodeSettings settings;
    settings.codec = codec;
    settings.chroma = format.chroma;
    settings.bitDepth = format.bitDepth;
    INFO(codecName(codec) << " " << chromaName(format.chroma) << " " << format.bitDepth << "-bit");
    if (!encoderSupports(codec, format.chroma, format.bitDepth)) {
        // The claim is checked: the encoder really refuses, with an error naming the format.
        CHECK_THROWS_AS(test::encodeTestGrid(settings), Error);
        WARN("skipped: this FFmpeg build's " << encoderName(codec) << " does not encode "
                                             << chromaName(format.chroma) << " " << format.bitDepth
                                             << "-bit");
        return;
    }
    const EncodedStream stream = test::encodeTestGrid(settings);
    CHECK(stream.description.chroma == format.chroma);
    CHECK(stream.description.bitDepth == format.bitDepth);
    const auto decoder = test::makeDecoder(stream);
    for (const uint32_t view : {24u, 12u, 3u, 24u}) {
        const YuvFrame frame = decoder->decode(view);
        CHECK(frame.chroma == format.chroma);
        CHECK(frame.bitDepth == format.bitDepth);
        CHECK(test::psnrRgb(test::toRgb(frame, stream.description), test::codecViews()[view]) > 27.0);
    }
}

TEST_CASE("Bad encoder settings and inputs give an error naming the problem", "[codec][encoder]") {
    const std::vector<ImageRGBA8>& views = test::codecViews();
    EncodeSettings settings;
    CHECK_THROWS_WITH(encodeViews(views, 4, 5, settings),
                      Catch::Contains("20 views") || Catch::Contains("25 views"));
    settings.crf = 64;
    CHECK_THROWS_WITH(encodeViews(views, 5, 5, settings), Catch::Contains("crf 64"));
    settings.crf = 0;
    settings.referenceView = 25;
    CHECK_THROWS_WITH(encodeViews(views, 5, 5, settings), Catch::Contains("reference view 25"));
    settings.referenceView.reset();
    settings.bitDepth = 12;
    CHECK_THROWS_WITH(encodeViews(views, 5, 5, settings), Catch::Contains("bit depth 12"));
    settings.bitDepth = 8;
    settings.scheme = Scheme::Gop;
    settings.gopLength = 0;
    CHECK_THROWS_WITH(encodeViews(views, 5, 5, settings), Catch::Contains("GOP length 0"));
    std::vector<ImageRGBA8> odd(4, ImageRGBA8(63, 64));
    CHECK_THROWS_WITH(encodeViews(odd, 2, 2, EncodeSettings{}), Catch::Contains("even view size"));
    std::vector<ImageRGBA8> mixed(4, ImageRGBA8(64, 64));
    mixed[3] = ImageRGBA8(32, 32);
    CHECK_THROWS_WITH(encodeViews(mixed, 2, 2, EncodeSettings{}), Catch::Contains("view 3"));
}
