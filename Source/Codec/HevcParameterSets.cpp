#include "Codec/HevcParameterSets.hpp"

#include "Codec/BitReader.hpp"
#include "Codec/BitWriter.hpp"
#include "Core/Error.hpp"

#include <algorithm>

namespace lf::codec::hevc {

namespace {

uint32_t ueInRange(BitReader& reader, const char* field, uint32_t max) {
    const uint32_t value = reader.ue();
    if (value > max) {
        fail(Errc::BadAsset, "HEVC ", field, " = ", value, " is out of range (at most ", max, ")");
    }
    return value;
}

// profile_tier_level(1, maxSubLayersMinus1), §7.3.3.
void skipProfileTierLevel(BitReader& reader, uint32_t maxSubLayersMinus1) {
    reader.skip(96); // general profile (88 bits) and general_level_idc
    bool profilePresent[8] = {};
    bool levelPresent[8] = {};
    for (uint32_t i = 0; i < maxSubLayersMinus1; ++i) {
        profilePresent[i] = reader.flag();
        levelPresent[i] = reader.flag();
    }
    if (maxSubLayersMinus1 > 0) {
        reader.skip(2 * (8 - maxSubLayersMinus1)); // reserved_zero_2bits
    }
    for (uint32_t i = 0; i < maxSubLayersMinus1; ++i) {
        reader.skip((profilePresent[i] ? 88 : 0) + (levelPresent[i] ? 8 : 0));
    }
}

// scaling_list_data(), §7.3.4.
void skipScalingListData(BitReader& reader) {
    for (int sizeId = 0; sizeId < 4; ++sizeId) {
        for (int matrixId = 0; matrixId < 6; matrixId += (sizeId == 3) ? 3 : 1) {
            if (!reader.flag()) { // scaling_list_pred_mode_flag
                reader.ue();      // scaling_list_pred_matrix_id_delta
                continue;
            }
            const int coefficients = std::min(64, 1 << (4 + (sizeId << 1)));
            if (sizeId > 1) {
                reader.se(); // scaling_list_dc_coef_minus8
            }
            for (int i = 0; i < coefficients; ++i) {
                reader.se(); // scaling_list_delta_coef
            }
        }
    }
}

} // namespace

SpsInfo parseSps(std::span<const uint8_t> rbsp) {
    BitReader reader(rbsp);
    SpsInfo sps;
    reader.skip(4); // sps_video_parameter_set_id
    const uint32_t maxSubLayersMinus1 = reader.bits(3);
    if (maxSubLayersMinus1 > 6) {
        fail(Errc::BadAsset, "HEVC sps_max_sub_layers_minus1 = ", maxSubLayersMinus1,
             " is out of range (at most 6)");
    }
    reader.skip(1); // sps_temporal_id_nesting_flag
    skipProfileTierLevel(reader, maxSubLayersMinus1);
    sps.id = ueInRange(reader, "sps_seq_parameter_set_id", 15);
    sps.chromaFormatIdc = ueInRange(reader, "chroma_format_idc", 3);
    if (sps.chromaFormatIdc == 3) {
        sps.separateColourPlanes = reader.flag();
    }
    reader.ue();         // pic_width_in_luma_samples
    reader.ue();         // pic_height_in_luma_samples
    if (reader.flag()) { // conformance_window_flag
        for (int i = 0; i < 4; ++i) {
            reader.ue();
        }
    }
    ueInRange(reader, "bit_depth_luma_minus8", 8);
    ueInRange(reader, "bit_depth_chroma_minus8", 8);
    sps.log2MaxPocLsb = int(ueInRange(reader, "log2_max_pic_order_cnt_lsb_minus4", 12)) + 4;
    const bool orderingInfoPresent = reader.flag();
    for (uint32_t i = orderingInfoPresent ? 0 : maxSubLayersMinus1; i <= maxSubLayersMinus1; ++i) {
        reader.ue(); // sps_max_dec_pic_buffering_minus1
        reader.ue(); // sps_max_num_reorder_pics
        reader.ue(); // sps_max_latency_increase_plus1
    }
    for (int i = 0; i < 6; ++i) {
        reader.ue(); // coding block, transform block sizes and hierarchy depths
    }
    if (reader.flag() && reader.flag()) { // scaling_list_enabled_flag, sps_scaling_list_data_present_flag
        skipScalingListData(reader);
    }
    reader.skip(2);      // amp_enabled_flag, sample_adaptive_offset_enabled_flag
    if (reader.flag()) { // pcm_enabled_flag
        reader.skip(8);  // pcm sample bit depths
        reader.ue();
        reader.ue();
        reader.skip(1);
    }
    sps.shortTermRefPicSetsPosition = reader.position();
    sps.shortTermRefPicSets = ueInRange(reader, "num_short_term_ref_pic_sets", 64);
    return sps;
}

PpsInfo parsePps(std::span<const uint8_t> rbsp) {
    BitReader reader(rbsp);
    PpsInfo pps;
    pps.id = ueInRange(reader, "pps_pic_parameter_set_id", 63);
    pps.spsId = ueInRange(reader, "pps_seq_parameter_set_id", 15);
    pps.dependentSliceSegments = reader.flag();
    pps.outputFlagPresent = reader.flag();
    pps.extraSliceHeaderBits = int(reader.bits(3));
    return pps;
}

int referenceSetIndexBits(uint32_t count) {
    int bits = 0;
    while ((1u << bits) < count) {
        ++bits;
    }
    return bits;
}

std::vector<uint8_t> rewriteSpsReferenceSets(std::span<const uint8_t> rbsp, const SpsInfo& sps,
                                             std::span<const SingleReferenceRps> sets) {
    if (sps.shortTermRefPicSets != 0) {
        fail(Errc::BadAsset, "HEVC SPS already carries ", sps.shortTermRefPicSets,
             " short-term reference picture sets; the single-I decoder expects libx265's none");
    }
    if (sets.empty() || sets.size() > 64) {
        fail(Errc::BadAsset, "an HEVC SPS holds 1 to 64 short-term reference picture sets, not ",
             sets.size());
    }
    // The RBSP ends with the stop bit: the last set bit.
    size_t stopBit = rbsp.size() * 8;
    while (stopBit > 0) {
        --stopBit;
        if ((rbsp[stopBit >> 3] >> (7 - (stopBit & 7))) & 1) {
            break;
        }
    }
    const size_t afterCount = sps.shortTermRefPicSetsPosition + 1; // ue(0) is a single '1'
    if (stopBit < afterCount) {
        fail(Errc::BadAsset, "HEVC SPS has no rbsp_stop_one_bit after num_short_term_ref_pic_sets");
    }
    BitWriter writer;
    writer.copy(rbsp, 0, sps.shortTermRefPicSetsPosition);
    writer.ue(uint32_t(sets.size()));
    for (size_t i = 0; i < sets.size(); ++i) {
        if (i != 0) {
            writer.flag(false); // inter_ref_pic_set_prediction_flag
        }
        writer.ue(1);                    // num_negative_pics
        writer.ue(0);                    // num_positive_pics
        writer.ue(sets[i].deltaPoc - 1); // delta_poc_s0_minus1
        writer.flag(true);               // used_by_curr_pic_s0_flag
    }
    writer.copy(rbsp, afterCount, stopBit);
    writer.trailingBits();
    return writer.bytes();
}

} // namespace lf::codec::hevc
