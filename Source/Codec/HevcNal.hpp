#pragma once
// H.265 Annex B byte streams: splitting into NAL units, the NAL header, and the emulation-prevention
// bytes (0x000003) that keep start codes out of the payload. Edits are made on the RBSP (bytes with the
// prevention bytes removed) and escaped again afterwards.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace lf::codec::hevc {

enum NalType : int {
    kNalTrailN = 0,
    kNalTrailR = 1,
    kNalBlaWLp = 16,
    kNalRsvIrap23 = 23,
    kNalVps = 32,
    kNalSps = 33,
    kNalPps = 34,
};

inline constexpr size_t kNalHeaderBytes = 2;

// The NAL units of an Annex B stream, without their start codes (header + escaped payload). Throws
// lf::Error when the bytes do not start with a start code or a unit is shorter than its header.
std::vector<std::span<const uint8_t>> splitAnnexB(std::span<const uint8_t> stream);

// nal_unit_type of a NAL unit (header + payload).
int nalType(std::span<const uint8_t> nal);
inline bool isIrap(int type) {
    return type >= kNalBlaWLp && type <= kNalRsvIrap23;
}
inline bool isSlice(int type) {
    return type < kNalVps;
}

// The RBSP of an escaped payload: every 0x03 that follows two zero bytes is dropped.
std::vector<uint8_t> removeEmulationPrevention(std::span<const uint8_t> payload);
// The escaped payload of an RBSP: 0x03 inserted before any 0x00-0x03 that follows two zero bytes, and
// after a final zero byte.
std::vector<uint8_t> addEmulationPrevention(std::span<const uint8_t> rbsp);

// Appends a 4-byte start code and the NAL unit.
void appendAnnexB(std::vector<uint8_t>& stream, std::span<const uint8_t> nal);

} // namespace lf::codec::hevc
