#include "Codec/HevcSingleIPatcher.hpp"

#include "Codec/BitReader.hpp"
#include "Codec/BitWriter.hpp"
#include "Codec/HevcNal.hpp"
#include "Core/Assert.hpp"
#include "Core/Error.hpp"

#include <array>

namespace lf::codec::hevc {

namespace {

constexpr uint32_t kSliceTypeP = 1;

std::vector<uint8_t> rbspOf(std::span<const uint8_t> nal) {
    return removeEmulationPrevention(nal.subspan(kNalHeaderBytes));
}

std::vector<uint8_t> nalOf(std::span<const uint8_t> nal, std::span<const uint8_t> rbsp) {
    std::vector<uint8_t> out(nal.begin(), nal.begin() + kNalHeaderBytes);
    const std::vector<uint8_t> payload = addEmulationPrevention(rbsp);
    out.insert(out.end(), payload.begin(), payload.end());
    return out;
}

std::array<SingleReferenceRps, SingleIPatcher::kReferenceSets> referenceSets() {
    std::array<SingleReferenceRps, SingleIPatcher::kReferenceSets> sets{};
    sets[1].deltaPoc = 2; // set 0: POC 1 -> 0; set 1: POC 2 -> 0; the rest are never selected
    return sets;
}

} // namespace

SingleIPatcher::SingleIPatcher(std::span<const uint8_t> parameterSets) {
    for (const auto nal : splitAnnexB(parameterSets)) {
        learn(nal);
    }
    if (sps_.empty() || pps_.empty()) {
        fail(Errc::BadAsset, "HEVC parameter sets lack an SPS or a PPS (", sps_.size(), " SPS, ", pps_.size(),
             " PPS)");
    }
    for (const auto nal : splitAnnexB(parameterSets)) {
        appendAnnexB(parameterSets_, patchNal(nal, 0));
    }
}

void SingleIPatcher::learn(std::span<const uint8_t> nal) {
    const int type = nalType(nal);
    if (type == kNalSps) {
        const SpsInfo sps = parseSps(rbspOf(nal));
        sps_[sps.id] = sps;
    } else if (type == kNalPps) {
        const PpsInfo pps = parsePps(rbspOf(nal));
        pps_[pps.id] = pps;
    }
}

std::vector<uint8_t> SingleIPatcher::rewriteSps(std::span<const uint8_t> nal) const {
    const std::vector<uint8_t> rbsp = rbspOf(nal);
    const SpsInfo sps = parseSps(rbsp);
    const auto sets = referenceSets();
    return nalOf(nal, rewriteSpsReferenceSets(rbsp, sps, sets));
}

std::vector<uint8_t> SingleIPatcher::patchNal(std::span<const uint8_t> nal, int poc) const {
    const int type = nalType(nal);
    if (type == kNalSps) {
        return rewriteSps(nal);
    }
    if (poc != 0 && isSlice(type)) {
        if (isIrap(type)) {
            fail(Errc::BadAsset, "HEVC P packet holds an intra slice (NAL type ", type, ")");
        }
        return patchSlice(nal, poc);
    }
    return {nal.begin(), nal.end()};
}

std::vector<uint8_t> SingleIPatcher::patchSlice(std::span<const uint8_t> nal, int poc) const {
    std::vector<uint8_t> rbsp = rbspOf(nal);
    BitReader reader(rbsp);
    if (!reader.flag()) {
        fail(Errc::Unsupported,
             "HEVC P-frame has more than one slice segment; the single-I decoder needs one per picture");
    }
    const uint32_t ppsId = reader.ue();
    const auto pps = pps_.find(ppsId);
    if (pps == pps_.end()) {
        fail(Errc::BadAsset, "HEVC slice refers to PPS ", ppsId,
             ", which the stream's parameter sets do not hold");
    }
    const auto sps = sps_.find(pps->second.spsId);
    if (sps == sps_.end()) {
        fail(Errc::BadAsset, "HEVC PPS ", ppsId, " refers to SPS ", pps->second.spsId, ", which is missing");
    }
    reader.skip(size_t(pps->second.extraSliceHeaderBits));
    const uint32_t sliceType = reader.ue();
    if (sliceType != kSliceTypeP) {
        fail(Errc::BadAsset, "HEVC single-I packet holds slice type ", sliceType, ", expected P (1)");
    }
    if (pps->second.outputFlagPresent) {
        reader.skip(1);
    }
    if (sps->second.separateColourPlanes) {
        reader.skip(2);
    }
    const size_t pocPosition = reader.position();
    reader.skip(size_t(sps->second.log2MaxPocLsb));
    const size_t rpsPosition = reader.position();
    const bool fromSps = reader.flag();
    const uint32_t negative = fromSps ? 0 : reader.ue();
    const uint32_t positive = fromSps ? 0 : reader.ue();
    const uint32_t deltaMinus1 = fromSps ? 0 : reader.ue();
    const bool used = fromSps ? false : reader.flag();
    const int indexBits = referenceSetIndexBits(kReferenceSets);
    if (fromSps || negative != 1 || positive != 0 || deltaMinus1 != 0 || !used ||
        reader.position() - rpsPosition != size_t(1 + indexBits)) {
        fail(Errc::Unsupported,
             "HEVC P slice does not reference exactly the previous picture with an inline RPS; "
             "not a single-I pair as the encoder writes them");
    }
    overwriteBits(rbsp, pocPosition, uint32_t(poc), sps->second.log2MaxPocLsb);
    overwriteBits(rbsp, rpsPosition, 1, 1); // short_term_ref_pic_set_sps_flag
    overwriteBits(rbsp, rpsPosition + 1, uint32_t(poc == 1 ? 0 : 1), indexBits); // short_term_ref_pic_set_idx
    return nalOf(nal, rbsp);
}

std::vector<uint8_t> SingleIPatcher::patchIntra(std::span<const uint8_t> packet) const {
    std::vector<uint8_t> out;
    for (const auto nal : splitAnnexB(packet)) {
        appendAnnexB(out, patchNal(nal, 0));
    }
    return out;
}

std::vector<uint8_t> SingleIPatcher::patchPredicted(std::span<const uint8_t> packet, int poc) const {
    LF_ASSERT(poc == 1 || poc == 2, "single-I P-frames are decoded as POC 1 or 2, not ", poc);
    std::vector<uint8_t> out;
    for (const auto nal : splitAnnexB(packet)) {
        appendAnnexB(out, patchNal(nal, poc));
    }
    return out;
}

} // namespace lf::codec::hevc
