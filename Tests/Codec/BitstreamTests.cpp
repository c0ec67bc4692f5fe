// The bit-level pieces of the HEVC single-I patcher: exp-Golomb reading and writing, in-place field
// overwrites, emulation prevention, Annex B splitting, and the SPS / slice rewrites on real libx265 output.
#include "CodecFixtures.hpp"

#include "Codec/BitReader.hpp"
#include "Codec/BitWriter.hpp"
#include "Codec/HevcNal.hpp"
#include "Codec/HevcParameterSets.hpp"
#include "Codec/HevcSingleIPatcher.hpp"
#include "Core/Error.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace lf;
using namespace lf::codec;

TEST_CASE("Exp-Golomb codes read as H.265 defines them", "[codec][bitstream]") {
    // 1 | 010 | 011 | 00100 | 00101 -> ue 0, 1, 2, 3, 4; then 010 011 as se +1, -1.
    // Bits: 1010 0110 0100 0010 1010 011(0) = A6 42 A6
    const std::vector<uint8_t> bytes{0xA6, 0x42, 0xA6};
    BitReader reader(bytes);
    CHECK(reader.ue() == 0);
    CHECK(reader.ue() == 1);
    CHECK(reader.ue() == 2);
    CHECK(reader.ue() == 3);
    CHECK(reader.ue() == 4);
    CHECK(reader.se() == 1);
    CHECK(reader.se() == -1);
    CHECK(reader.position() == 23);
    CHECK_THROWS_AS(reader.bits(2), Error);
}

TEST_CASE("Bit writer and reader round-trip fields, ue and se", "[codec][bitstream]") {
    std::mt19937 random(7);
    std::vector<uint32_t> unsignedValues;
    std::vector<int32_t> signedValues;
    BitWriter writer;
    for (int i = 0; i < 500; ++i) {
        const uint32_t u = i < 300 ? uint32_t(i) : uint32_t(random());
        const int32_t s = int32_t(random() % 20001) - 10000;
        unsignedValues.push_back(u % 0xFFFFFFF0u);
        signedValues.push_back(s);
        writer.ue(unsignedValues.back());
        writer.bits(uint32_t(i) & 0x1F, 5);
        writer.se(s);
    }
    writer.trailingBits();
    CHECK(writer.position() % 8 == 0);
    BitReader reader(writer.bytes());
    for (int i = 0; i < 500; ++i) {
        REQUIRE(reader.ue() == unsignedValues[size_t(i)]);
        REQUIRE(reader.bits(5) == (uint32_t(i) & 0x1F));
        REQUIRE(reader.se() == signedValues[size_t(i)]);
    }
    CHECK(reader.flag()); // the stop bit
}

TEST_CASE("Overwriting a bit field leaves every other bit alone", "[codec][bitstream]") {
    std::vector<uint8_t> bytes{0xFF, 0x00, 0xFF};
    overwriteBits(bytes, 6, 0b0110, 4); // bits 6..9
    CHECK(bytes == std::vector<uint8_t>{0xFD, 0x80, 0xFF});
    CHECK_THROWS_AS(overwriteBits(bytes, 20, 0, 5), Error);

    BitWriter writer;
    writer.bits(0b1011, 4);
    const std::vector<uint8_t> source{0b11001010};
    writer.copy(source, 2, 7); // 00101
    CHECK(writer.position() == 9);
    CHECK(writer.bytes() == std::vector<uint8_t>{0b10110010, 0b10000000});
}

TEST_CASE("Emulation prevention bytes are removed and restored", "[codec][bitstream]") {
    using namespace hevc;
    CHECK(removeEmulationPrevention(std::vector<uint8_t>{0, 0, 3, 1, 5}) == std::vector<uint8_t>{0, 0, 1, 5});
    CHECK(addEmulationPrevention(std::vector<uint8_t>{0, 0, 1, 5}) == std::vector<uint8_t>{0, 0, 3, 1, 5});
    CHECK(addEmulationPrevention(std::vector<uint8_t>{0, 0, 0, 0}) == std::vector<uint8_t>{0, 0, 3, 0, 0, 3});
    CHECK(addEmulationPrevention(std::vector<uint8_t>{7, 0}) == std::vector<uint8_t>{7, 0, 3});
    CHECK(addEmulationPrevention(std::vector<uint8_t>{0, 0, 4}) == std::vector<uint8_t>{0, 0, 4});

    std::mt19937 random(3);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<uint8_t> rbsp(200);
        for (uint8_t& byte : rbsp) {
            byte = random() % 3 == 0 ? uint8_t(random() % 4) : 0; // mostly zeros and 1..3
        }
        rbsp.back() = 0x80; // an RBSP ends with the stop bit
        const std::vector<uint8_t> escaped = addEmulationPrevention(rbsp);
        for (size_t i = 2; i < escaped.size(); ++i) {
            REQUIRE_FALSE((escaped[i - 2] == 0 && escaped[i - 1] == 0 && escaped[i] <= 2));
        }
        REQUIRE(removeEmulationPrevention(escaped) == rbsp);
    }
}

TEST_CASE("Annex B streams split into NAL units", "[codec][bitstream]") {
    using namespace hevc;
    const std::vector<uint8_t> stream{0, 0, 0, 1, 0x40, 0x01, 0xAA, 0, 0, 1, 0x42, 0x01, 0xBB, 0xCC, 0, 0};
    const auto units = splitAnnexB(stream);
    REQUIRE(units.size() == 2);
    CHECK(nalType(units[0]) == kNalVps);
    CHECK(nalType(units[1]) == kNalSps);
    CHECK(units[0].size() == 3);
    CHECK(units[1].size() == 4); // trailing zeros belong to the byte stream
    CHECK_THROWS_AS(splitAnnexB(std::vector<uint8_t>{1, 2, 3}), Error);
    CHECK_THROWS_AS(splitAnnexB(std::vector<uint8_t>{0, 0, 1, 0x40}), Error); // shorter than a header
}

namespace {

EncodedStream hevcSingleI() {
    EncodeSettings settings;
    settings.codec = VideoCodec::Hevc;
    return test::encodeTestGrid(settings);
}

std::vector<uint8_t> rbspOfType(std::span<const uint8_t> stream, int type) {
    for (const auto nal : hevc::splitAnnexB(stream)) {
        if (hevc::nalType(nal) == type) {
            return hevc::removeEmulationPrevention(nal.subspan(hevc::kNalHeaderBytes));
        }
    }
    FAIL("no NAL unit of type " << type);
    return {};
}

} // namespace

TEST_CASE("The SPS rewrite adds reference picture sets and keeps every other field", "[codec][bitstream]") {
    using namespace hevc;
    const EncodedStream stream = hevcSingleI();
    const std::vector<uint8_t> original = rbspOfType(stream.description.codecPrivate, kNalSps);
    const SpsInfo sps = parseSps(original);
    CHECK(sps.chromaFormatIdc == 1);
    CHECK(sps.log2MaxPocLsb == 8);
    CHECK(sps.shortTermRefPicSets == 0); // libx265 codes its RPS in the slice headers

    const SingleIPatcher patcher(stream.description.codecPrivate);
    const std::vector<uint8_t> rewritten = rbspOfType(patcher.decoderParameterSets(), kNalSps);
    const SpsInfo patched = parseSps(rewritten);
    CHECK(patched.shortTermRefPicSets == SingleIPatcher::kReferenceSets);
    CHECK(patched.log2MaxPocLsb == sps.log2MaxPocLsb);
    CHECK(patched.shortTermRefPicSetsPosition == sps.shortTermRefPicSetsPosition);

    // Set 0: one negative picture at delta 1; set 1: inter-RPS flag 0, one negative picture at delta 2.
    BitReader reader(rewritten, patched.shortTermRefPicSetsPosition);
    REQUIRE(reader.ue() == 64);
    CHECK(reader.ue() == 1);
    CHECK(reader.ue() == 0);
    CHECK(reader.ue() == 0);
    CHECK(reader.flag());
    CHECK_FALSE(reader.flag());
    CHECK(reader.ue() == 1);
    CHECK(reader.ue() == 0);
    CHECK(reader.ue() == 1);
    CHECK(reader.flag());
    CHECK_THROWS_AS(rewriteSpsReferenceSets(rewritten, patched, std::vector<SingleReferenceRps>(2)), Error);
}

TEST_CASE("P slices are patched in place to POC 1 or 2 referencing POC 0", "[codec][bitstream]") {
    using namespace hevc;
    const EncodedStream stream = hevcSingleI();
    const SingleIPatcher patcher(stream.description.codecPrivate);
    const std::vector<uint8_t>& packet = stream.packets[1].bytes;
    for (const int poc : {1, 2}) {
        const std::vector<uint8_t> patched = patcher.patchPredicted(packet, poc);
        const std::vector<uint8_t> before = rbspOfType(packet, kNalTrailR);
        const std::vector<uint8_t> after = rbspOfType(patched, kNalTrailR);
        REQUIRE(after.size() == before.size());
        BitReader reader(after);
        CHECK(reader.flag());    // first_slice_segment_in_pic_flag
        CHECK(reader.ue() == 0); // PPS id
        CHECK(reader.ue() == 1); // P slice
        CHECK(reader.bits(8) == uint32_t(poc));
        CHECK(reader.flag()); // short_term_ref_pic_set_sps_flag
        CHECK(reader.bits(6) == uint32_t(poc - 1));
        // Only those 8 + 7 bits changed; the rest of the slice is bit for bit the same.
        const size_t changedEnd = reader.position();
        BitReader a(before, changedEnd), b(after, changedEnd);
        while (a.remaining() >= 32) {
            REQUIRE(a.bits(32) == b.bits(32));
        }
    }
    CHECK_THROWS_AS(patcher.patchPredicted(packet, 3), Error);
    CHECK_THROWS_AS(patcher.patchPredicted(stream.packets[0].bytes, 1), Error); // an intra slice
}

TEST_CASE("Malformed parameter sets give an error, not a crash", "[codec][bitstream]") {
    using namespace hevc;
    const EncodedStream stream = hevcSingleI();
    const std::vector<uint8_t> sps = rbspOfType(stream.description.codecPrivate, kNalSps);
    for (size_t length = 0; length < 12; ++length) {
        CHECK_THROWS_AS(parseSps(std::span(sps).first(length)), Error);
    }
    CHECK_THROWS_AS(parsePps(std::vector<uint8_t>{}), Error);
    CHECK_THROWS_AS(SingleIPatcher(std::vector<uint8_t>{0, 0, 1, 0x40, 0x01, 0x0C}), Error); // a VPS only
}
