#pragma once
// The few fields of H.265 parameter sets the single-I decoder needs (ITU-T H.265 §7.3.2.2 and §7.3.2.3),
// and the SPS rewrite that gives it short-term reference picture sets to point P slices at.
// Inputs are RBSPs (NAL header and emulation prevention removed).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace lf::codec::hevc {

struct SpsInfo {
    uint32_t id = 0;
    uint32_t chromaFormatIdc = 0;
    bool separateColourPlanes = false;
    int log2MaxPocLsb = 0;
    uint32_t shortTermRefPicSets = 0;
    size_t shortTermRefPicSetsPosition = 0; // bit position of num_short_term_ref_pic_sets
};

struct PpsInfo {
    uint32_t id = 0;
    uint32_t spsId = 0;
    bool dependentSliceSegments = false;
    bool outputFlagPresent = false;
    int extraSliceHeaderBits = 0;
};

// Throw lf::Error naming the field for a truncated or out-of-range parameter set.
SpsInfo parseSps(std::span<const uint8_t> rbsp);
PpsInfo parsePps(std::span<const uint8_t> rbsp);

// One short-term RPS with a single negative reference `deltaPoc` pictures back (used by the current
// picture): what a P-frame predicted from the POC-0 reference uses at POC `deltaPoc`.
struct SingleReferenceRps {
    uint32_t deltaPoc = 1;
};

// The SPS RBSP with num_short_term_ref_pic_sets = sets.size() and those sets, everything else kept.
// The SPS must carry none (libx265 codes its RPS in the slice headers). Throws lf::Error otherwise.
std::vector<uint8_t> rewriteSpsReferenceSets(std::span<const uint8_t> rbsp, const SpsInfo& sps,
                                             std::span<const SingleReferenceRps> sets);

// Bits of short_term_ref_pic_set_idx for `count` sets in the SPS: Ceil(Log2(count)).
int referenceSetIndexBits(uint32_t count);

} // namespace lf::codec::hevc
