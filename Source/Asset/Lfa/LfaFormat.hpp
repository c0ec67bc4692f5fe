#pragma once
// The .lfa light field asset format: constants, limits and the in-memory form of a file's contents.
// docs/asset-format.md specifies the bytes; keep the two in step. Everything is little-endian.
#include "Codec/CodecTypes.hpp"
#include "Core/Grid.hpp"
#include "Core/Image.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace lf::lfa {

// "\x89LFA\r\n\x1a\n": the high byte catches 7-bit transfers, CR LF and ^Z catch text-mode conversion.
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'L', 'F', 'A', '\r', '\n', 0x1a, '\n'};

// A reader reads every file of its major version; a newer minor only adds fields after the ones it
// knows (longer header, metadata or index entries), which it skips. A newer major is refused.
inline constexpr std::uint16_t kMajorVersion = 1;
inline constexpr std::uint16_t kMinorVersion = 0;

inline constexpr std::uint32_t kHeaderSize = 128;    // v1.0 header; newer minors may be longer
inline constexpr std::uint32_t kIndexEntrySize = 32; // v1.0 entry; newer minors may be longer
inline constexpr std::uint32_t kFocusMapHeaderSize = 24;
inline constexpr std::uint32_t kFocusMapEntrySize = 16;
inline constexpr std::uint32_t kFlagFocusMaps = 1u; // header flags bit 0

// Refusal limits: far above any real asset, low enough that a hostile file cannot make the reader
// allocate more than a few hundred MiB before a checksum has been verified.
inline constexpr std::uint32_t kMaxGridSide = 64;    // as the folder loader
inline constexpr std::uint32_t kMaxViewSide = 16384; // as the image loader
inline constexpr std::uint32_t kMaxHeaderSize = 4096;
inline constexpr std::uint32_t kMaxMetadataSize = 1u << 20;
inline constexpr std::uint32_t kMaxBlobSize = 64u << 10; // codec private data, cooker strings
inline constexpr std::uint32_t kMaxIndexEntrySize = 256;
inline constexpr std::uint32_t kMaxIndexCompressedSize = 16u << 20;
inline constexpr std::uint32_t kMaxPacketSize = 64u << 20;
inline constexpr std::uint32_t kMaxTimeFrames = 1; // time frames are reserved in the layout; v1.0 plays 1

enum class SampleFormat : std::uint8_t { Float32 = 2 }; // 1 is reserved for float16

// What the metadata block holds. `grid` is in the DESIGN convention (no flips); `stream.width`,
// `stream.height` and `stream.referenceView` are the grid's view size and the reference view.
struct Metadata {
    GridMetadata grid;
    codec::StreamDescription stream;
    std::uint32_t timeFrames = 1;
    std::string cookerVersion;    // e.g. "lightfield 0.1.0"
    std::string cookerParameters; // the cook settings as text, for `lightfield info` and re-cook checks
};

// Precomputed focus maps, one per grid cell: cell (c, r), 0 <= c < columns - 1, 0 <= r < rows - 1,
// holds the focus map (disparity in px per column step, the novel view's image space) of the novel
// view at grid position (c + 0.5, r + 0.5). Row-major: maps[r * (columns - 1) + c].
struct FocusMaps {
    int width = 0; // map resolution, at most the view size
    int height = 0;
    std::vector<ImageF> maps; // 1 channel each, width x height
};

// A whole file's contents, for the writer; the reader hands out the same parts on demand.
struct Contents {
    Metadata metadata;
    std::vector<codec::EncodedPacket> packets; // decode order
    std::optional<FocusMaps> focusMaps;
};

// An index entry as stored: where a packet lies and how to check it.
struct PacketEntry {
    std::uint64_t offset = 0; // from the start of the packet section
    std::uint32_t size = 0;
    std::uint32_t crc32 = 0;
    codec::PacketInfo info;
};

} // namespace lf::lfa
