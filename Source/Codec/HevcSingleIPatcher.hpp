#pragma once
// Makes FFmpeg's HEVC decoder decode any single-I P-frame after the one decoded I-frame (DESIGN §4).
//
// libx265 encodes each view as a 2-frame sequence (reference I, view P): every P has POC 1 and an
// inline short-term RPS "one picture back". Sending a second such P to a decoder that holds the I
// fails ("Duplicate POC"). So, once, the SPS gets 64 short-term RPS (set 0: POC - 1, set 1: POC - 2,
// the rest fillers), and each P slice header is patched in place: slice_pic_order_cnt_lsb becomes 1 or
// 2, alternating between decodes, and the 7-bit inline RPS (flag 0, ue 1, ue 0, ue 0, flag 1) becomes
// short_term_ref_pic_set_sps_flag = 1 plus a 6-bit index (0 or 1): the same width, so no later bit
// moves and the slice data is untouched. Each P then references POC 0 only, the previous P drops out
// of the DPB, and the POC differs from the previous P's.
#include "Codec/HevcParameterSets.hpp"

#include <cstdint>
#include <map>
#include <span>
#include <vector>

namespace lf::codec::hevc {

class SingleIPatcher {
public:
    // `parameterSets`: the stream's Annex B VPS/SPS/PPS (libx265's global headers). Throws lf::Error
    // when they are malformed or not of the shape libx265 writes.
    explicit SingleIPatcher(std::span<const uint8_t> parameterSets);

    // The parameter sets to open the decoder with (SPS rewritten).
    const std::vector<uint8_t>& decoderParameterSets() const { return parameterSets_; }

    // An intra packet with any in-band SPS rewritten the same way.
    std::vector<uint8_t> patchIntra(std::span<const uint8_t> packet) const;
    // A P packet of the stream, decoded as POC `poc` (1 or 2) predicted from POC 0.
    std::vector<uint8_t> patchPredicted(std::span<const uint8_t> packet, int poc) const;

    static constexpr uint32_t kReferenceSets = 64; // 6 index bits: the inline RPS's 7 bits minus the flag

private:
    std::vector<uint8_t> patchNal(std::span<const uint8_t> nal, int poc) const;
    std::vector<uint8_t> patchSlice(std::span<const uint8_t> nal, int poc) const;
    std::vector<uint8_t> rewriteSps(std::span<const uint8_t> nal) const;
    void learn(std::span<const uint8_t> nal);

    std::map<uint32_t, SpsInfo> sps_;
    std::map<uint32_t, PpsInfo> pps_;
    std::vector<uint8_t> parameterSets_;
};

} // namespace lf::codec::hevc
