#pragma once
// zlib for the .lfa index and focus maps: CRC-32 (the zlib/PNG polynomial) and Deflate in a zlib
// stream. Inflation is bounded: it never produces more than the size the file declares.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lf::lfa {

std::uint32_t crc32(std::span<const std::uint8_t> bytes);

// Level 9, so the same input always gives the same bytes (zlib is deterministic for a given level).
std::vector<std::uint8_t> deflate(std::span<const std::uint8_t> bytes);

// Inflates to exactly `expectedSize` bytes; throws lf::Error naming `what` when the stream is corrupt,
// ends early, or holds more than that.
std::vector<std::uint8_t> inflate(std::span<const std::uint8_t> compressed, std::size_t expectedSize,
                                  const std::string& what);

} // namespace lf::lfa
