#pragma once
// zlib for the .lfa index and focus maps: CRC-32 (the zlib/PNG polynomial) and Deflate in a zlib
// stream. Inflation is bounded: it never produces more than the size the file declares.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lf::lfa {

std::uint32_t crc32(std::span<const std::uint8_t> bytes);

// The reader's checksum test. A fuzzing build (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, the libFuzzer
// convention) accepts every checksum, so the fuzzer's mutations reach the validation behind the CRCs and
// the decoder; that validation must hold on its own.
inline bool checksumMatches(std::span<const std::uint8_t> bytes, std::uint32_t expected) {
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
    static_cast<void>(bytes);
    static_cast<void>(expected);
    return true;
#else
    return crc32(bytes) == expected;
#endif
}

// The same test for a block that holds its own CRC: `expected` against the CRC-32 of `bytes` with the four
// bytes at `fieldOffset` (the CRC field itself) taken as zero.
inline bool checksumMatchesWithFieldZeroed(std::span<const std::uint8_t> bytes, std::size_t fieldOffset,
                                           std::uint32_t expected) {
    std::vector<std::uint8_t> zeroed(bytes.begin(), bytes.end());
    for (std::size_t i = fieldOffset; i < fieldOffset + 4 && i < zeroed.size(); ++i) {
        zeroed[i] = 0;
    }
    return checksumMatches(zeroed, expected);
}

// Level 9, so the same input always gives the same bytes (zlib is deterministic for a given level).
std::vector<std::uint8_t> deflate(std::span<const std::uint8_t> bytes);

// Inflates to exactly `expectedSize` bytes; throws lf::Error naming `what` when the stream is corrupt,
// ends early, or holds more than that.
std::vector<std::uint8_t> inflate(std::span<const std::uint8_t> compressed, std::size_t expectedSize,
                                  const std::string& what);

} // namespace lf::lfa
