// Bad data never crashes the decoder: truncated, corrupt or missing packets and inconsistent packet lists
// give lf::Error, and the decoder decodes correctly again afterwards. Hardware decoding falls back.
#include "CodecFixtures.hpp"

#include "Codec/CodecNames.hpp"
#include "Core/Error.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace lf;
using namespace lf::codec;

namespace {

EncodedStream singleI(VideoCodec codec) {
    EncodeSettings settings;
    settings.codec = codec;
    return test::encodeTestGrid(settings);
}

} // namespace

// Truncation is caught by the recorded packet size (codecs conceal short frames); noise and empty or
// header-only packets by FFmpeg (AV_EF_EXPLODE) or by the checks on the decoded picture.
TEST_CASE("Truncated and corrupt packets give an error, then the decoder recovers", "[codec][decoder]") {
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    INFO(codecName(codec));
    const EncodedStream good = singleI(codec);
    const YuvFrame expected = test::makeDecoder(good)->decode(7);

    struct Damage {
        const char* name;
        size_t packet;
        std::vector<uint8_t> (*apply)(std::vector<uint8_t>);
    };
    const Damage damages[] = {
        {"P truncated to a quarter", 1,
         [](std::vector<uint8_t> b) {
             return std::vector<uint8_t>(b.begin(), b.begin() + std::ptrdiff_t(b.size() / 4));
         }},
        {"I truncated to a quarter", 0,
         [](std::vector<uint8_t> b) {
             return std::vector<uint8_t>(b.begin(), b.begin() + std::ptrdiff_t(b.size() / 4));
         }},
        {"P replaced by noise", 1,
         [](std::vector<uint8_t> b) {
             for (size_t i = 0; i < b.size(); ++i) {
                 b[i] = uint8_t(i * 151 + 17);
             }
             return b;
         }},
        {"P emptied", 1,
         [](std::vector<uint8_t>) {
             return std::vector<uint8_t>{};
         }},
        {"P header bytes only", 1,
         [](std::vector<uint8_t> b) {
             return std::vector<uint8_t>(b.begin(), b.begin() + 3);
         }},
    };
    for (const Damage& damage : damages) {
        INFO(damage.name);
        EncodedStream bad = good;
        bad.packets[damage.packet].bytes = damage.apply(bad.packets[damage.packet].bytes);
        // The damaged packet is the one view 0 (P) or the reference (I) needs.
        const uint32_t view = bad.packets[damage.packet].info.view;
        const auto decoder = test::makeDecoder(bad);
        CHECK_THROWS_AS(decoder->decode(view), Error);
        // Without a recorded size the codec may conceal the damage, but it never crashes: a picture or an
        // error.
        EncodedStream unsized = bad;
        for (EncodedPacket& packet : unsized.packets) {
            packet.info.size = 0;
        }
        try {
            const YuvFrame concealed = test::makeDecoder(unsized)->decode(view);
            CHECK(concealed.width == 64);
        } catch (const Error&) {
        }
        if (damage.packet != 0) {
            // Another view decodes correctly after the failure (the decoder restarts from the I-frame).
            REQUIRE(test::samePlanes(decoder->decode(7), expected));
        }
    }
}

TEST_CASE("Fetch failures, missing views and inconsistent packet lists give errors", "[codec][decoder]") {
    const EncodedStream stream = singleI(VideoCodec::Vp9);
    std::vector<PacketInfo> infos = test::packetInfos(stream);
    {
        ViewDecoder decoder(stream.description, infos, [](uint32_t index) -> std::vector<uint8_t> {
            fail(Errc::BadAsset, "packet ", index, " failed its checksum");
        });
        CHECK_THROWS_WITH(decoder.decode(3), Catch::Contains("checksum"));
    }
    {
        const auto decoder = test::makeDecoder(stream);
        CHECK_THROWS_WITH(decoder->decode(25), Catch::Contains("view 25"));
    }
    auto broken = infos;
    broken[4].dependsOn = 3;
    CHECK_THROWS_WITH(ViewDecoder(stream.description, broken, test::fetcherOf(stream)),
                      Catch::Contains("packet 4"));
    broken = infos;
    broken[5].view = broken[6].view;
    CHECK_THROWS_WITH(ViewDecoder(stream.description, broken, test::fetcherOf(stream)),
                      Catch::Contains("both hold"));
    broken = infos;
    broken[2].type = FrameType::Intra;
    CHECK_THROWS_AS(ViewDecoder(stream.description, broken, test::fetcherOf(stream)), Error);
    StreamDescription wrongReference = stream.description;
    wrongReference.referenceView = 0;
    CHECK_THROWS_WITH(ViewDecoder(wrongReference, infos, test::fetcherOf(stream)),
                      Catch::Contains("reference"));
    CHECK_THROWS_AS(ViewDecoder(stream.description, std::vector<PacketInfo>{}, test::fetcherOf(stream)),
                    Error);

    // Descriptions no decoder accepts are refused before anything is decoded.
    StreamDescription bad = stream.description;
    bad.bitDepth = 12;
    CHECK_THROWS_WITH(ViewDecoder(bad, infos, test::fetcherOf(stream)), Catch::Contains("bit depth 12"));
    bad = stream.description;
    bad.codec = VideoCodec(9);
    CHECK_THROWS_WITH(ViewDecoder(bad, infos, test::fetcherOf(stream)), Catch::Contains("codec 9"));
    bad = stream.description;
    bad.width = 63;
    CHECK_THROWS_WITH(ViewDecoder(bad, infos, test::fetcherOf(stream)), Catch::Contains("odd"));
    bad = stream.description;
    bad.height = 0;
    CHECK_THROWS_AS(ViewDecoder(bad, infos, test::fetcherOf(stream)), Error);

    // A description that does not match the packets: the decoded picture is refused.
    StreamDescription wrongSize = stream.description;
    wrongSize.width = 32;
    ViewDecoder mismatched(wrongSize, infos, test::fetcherOf(stream));
    CHECK_THROWS_WITH(mismatched.decode(3), Catch::Contains("64 x 64"));

    const EncodedStream hevc = singleI(VideoCodec::Hevc);
    StreamDescription noParameterSets = hevc.description;
    noParameterSets.codecPrivate.clear();
    CHECK_THROWS_WITH(ViewDecoder(noParameterSets, test::packetInfos(hevc), test::fetcherOf(hevc)),
                      Catch::Contains("parameter sets"));
}

TEST_CASE("Hardware decoding is tried on request and falls back to software", "[codec][decoder]") {
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    const EncodedStream stream = singleI(codec);
    std::vector<std::string> lines;
    DecoderOptions options;
    options.hardware = true;
    options.log = [&lines](const std::string& line) {
        lines.push_back(line);
    };
    const auto hardware = test::makeDecoder(stream, options);
    const auto software = test::makeDecoder(stream);
    for (const uint32_t view : {12u, 0u, 24u}) {
        const YuvFrame frame = hardware->decode(view);
        // Decoders are bit-exact by the standard, hardware ones included.
        CHECK(test::samePlanes(frame, software->decode(view)));
    }
    REQUIRE(lines.size() == 1); // one line, at the first decode, saying which way it went
    CHECK((lines[0].find(hardware->usingHardware() ? "hardware decoding with" : "decoding in software") !=
           std::string::npos));
    CHECK_FALSE(software->usingHardware());
}

TEST_CASE("Random bit flips in packets give a picture or an error, never a crash", "[codec][decoder]") {
    const VideoCodec codec = GENERATE(VideoCodec::Vp9, VideoCodec::Hevc);
    INFO(codecName(codec));
    const EncodedStream good = singleI(codec);
    uint64_t state = 99;
    auto next = [&state] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return uint32_t(state >> 33);
    };
    int errors = 0;
    for (int trial = 0; trial < 60; ++trial) {
        EncodedStream bad = good;
        const size_t packet = next() % bad.packets.size();
        std::vector<uint8_t>& bytes = bad.packets[packet].bytes;
        for (int flip = 0; flip < 1 + trial % 4; ++flip) {
            const size_t bit = next() % (bytes.size() * 8);
            bytes[bit / 8] = uint8_t(bytes[bit / 8] ^ (1u << (bit % 8)));
        }
        const auto decoder = test::makeDecoder(bad);
        try {
            const YuvFrame frame = decoder->decode(bad.packets[packet].info.view);
            CHECK(frame.width == 64); // concealed or harmless: still a whole picture
        } catch (const Error&) {
            ++errors;
        }
    }
    CHECK(errors > 0); // some flips are detected, so the check above is not vacuous
}
