#pragma once
// The .lfa light field asset format: constants, limits and the in-memory form of a file's contents.
// docs/asset-format.md specifies the bytes; keep the two in step. Everything is little-endian.
#include "Codec/CodecTypes.hpp"
#include "Core/Grid.hpp"
#include "Core/Image.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace lf::lfa {

// "\x89LFA\r\n\x1a\n": the high byte catches 7-bit transfers, CR LF and ^Z catch text-mode conversion.
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'L', 'F', 'A', '\r', '\n', 0x1a, '\n'};
// "\x89LFP\r\n\x1a\n": a partial cook (one shard's packets, docs/asset-format.md "Partial cooks"). Its own
// magic, so no player mistakes a part for an asset: a reader of either kind refuses the other by name.
inline constexpr std::array<std::uint8_t, 8> kPartialMagic = {0x89, 'L', 'F', 'P', '\r', '\n', 0x1a, '\n'};

// A reader reads every file of its major version; a newer minor only adds fields after the ones it
// knows (longer header, metadata or index entries), which it skips. A newer major is refused.
inline constexpr std::uint16_t kMajorVersion = 1;
// 1.1: coded focus maps, partial cooks; 1.2: per-view disparity. 1.0 and 1.1 still read, and the writer
// writes 1.1 unless the file holds a view-disparity section (so a 1.1 reader reads every file it could
// before).
inline constexpr std::uint16_t kMinorVersion = 2;

inline constexpr std::uint32_t kHeaderSizeV1_0 = 128; // 1.0 header
inline constexpr std::uint32_t kHeaderSizeV1_1 = 160; // 1.1 header: 1.0's + the coded-map and shard sections
inline constexpr std::uint32_t kHeaderSize = 176;     // 1.2 header: 1.1's + the view-disparity section
inline constexpr std::uint32_t kIndexEntrySize = 32;  // 1.0 and 1.1 entry; newer minors may be longer
inline constexpr std::uint32_t kFocusMapHeaderSize = 24;
inline constexpr std::uint32_t kFocusMapEntrySize = 16;
inline constexpr std::uint32_t kFlagFocusMaps = 1u;      // bit 0: float32 focus-map section (1.0)
inline constexpr std::uint32_t kFlagCodedFocusMaps = 2u; // bit 1: coded focus-map section (1.1)
inline constexpr std::uint32_t kFlagShard = 4u;          // bit 2: shard section (1.1, partial cooks only)
inline constexpr std::uint32_t kFlagViewDisparity = 8u;  // bit 3: view-disparity section (1.2)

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
inline constexpr std::uint32_t kMaxTimeFrames = 1; // time frames are reserved in the layout; v1.x plays 1
inline constexpr std::uint32_t kCodedMapHeaderSize = 40;
inline constexpr std::uint32_t kCodedMapEntrySize = 24;
inline constexpr int kMaxViewDisparityDivisor = 16;
// The view-disparity section's codec byte for lossless maps (LfaLosslessMaps.cpp), beside
// codec::VideoCodec's.
inline constexpr std::uint8_t kLosslessMapCodec = 3;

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

// Maps coded like the views: each map quantised to codes over [codeMin, codeMax] (code k is codeMin + k
// (codeMax - codeMin) / (2^bits - 1)) and stored as the luma of a single-I video stream of the maps (the
// map's index in place of the view index): the reference map is the intra frame, every other map a P-frame
// predicted from it alone. Chroma is constant mid-grey. Two sections hold such a stream:
// - coded focus maps (1.1, docs/asset-format.md "Coded focus-map section"): one map per grid cell (index
//   r (columns - 1) + c), 8-bit;
// - view disparity (1.2, "View-disparity section"): one map per view (index r columns + c), 8- or 10-bit,
//   at the view size / divisor.
struct CodedMaps {
    float codeMin = 0.0f;
    float codeMax = 0.0f;
    int divisor = 1; // view disparity: map size = ceil(view size / divisor); focus maps: 1
    // View disparity only: each map's codes predicted and Deflated (encodeLosslessMap), every packet intra
    // and alone; stream.codec, chroma and codecPrivate are then unused.
    bool lossless = false;
    codec::StreamDescription stream; // width x height = the map size; referenceView = the reference map
    // Decode order: the reference map's intra packet, then the other maps ascending (a partial cook: those
    // of its shard).
    std::vector<codec::EncodedPacket> packets;
};
using CodedFocusMaps = CodedMaps;

// One map as the stream's picture (codes of the stream's bit depth in luma, mid-grey chroma) and back.
// Non-finite samples become code 0; values outside the range are clamped.
codec::YuvFrame quantiseMap(const ImageF& map, const CodedMaps& maps);
// lf::Error naming `what` when the frame is not the stream's size and depth.
ImageF dequantiseMap(const codec::YuvFrame& frame, const CodedMaps& maps, const std::string& what);
// The codes alone (the stream's bit depth) and back.
std::vector<std::uint16_t> mapCodes(const ImageF& map, const CodedMaps& maps);
ImageF mapValues(std::span<const std::uint16_t> codes, const CodedMaps& maps);
// A lossless packet: the map's codes, predicted from their neighbours, zigzagged and Deflated; and back
// (lf::Error naming `what` for a corrupt packet or a code outside the bit depth).
std::vector<std::uint8_t> encodeLosslessMap(const ImageF& map, const CodedMaps& maps);
ImageF decodeLosslessMap(std::span<const std::uint8_t> packet, const CodedMaps& maps,
                         const std::string& what);

// A partial cook's shard section (docs/asset-format.md, "Partial cooks"): which shard it is, the views and
// cells it holds, and a hash of each input view's pixels (Cook's viewHash) so parts can be checked against
// each other and against their inputs.
struct ShardInfo {
    std::uint32_t index = 1; // shard K of N, from 1
    std::uint32_t count = 1;
    std::uint64_t referenceHash = 0;
    struct View {
        std::uint32_t view = 0; // view order
        std::uint64_t hash = 0;
        bool operator==(const View&) const = default;
    };
    std::vector<View> views;          // ascending, never the reference
    std::vector<std::uint32_t> cells; // focus-map cells, ascending
};

// A whole file's contents, for the writer; the reader hands out the same parts on demand.
struct Contents {
    Metadata metadata;
    std::vector<codec::EncodedPacket> packets; // decode order
    std::optional<FocusMaps> focusMaps;        // float32 (the 1.0 section); the cooker writes codedMaps
    std::optional<CodedFocusMaps> codedMaps;
    std::optional<CodedMaps> viewDisparity; // 1.2: each view's own disparity (Cook/ViewDisparityCoding.hpp)
    std::optional<ShardInfo> shard;         // a partial cook (kPartialMagic): the views and cells it holds
};

// An index entry as stored: where a packet lies and how to check it.
struct PacketEntry {
    std::uint64_t offset = 0; // from the start of the packet section
    std::uint32_t size = 0;
    std::uint32_t crc32 = 0;
    codec::PacketInfo info;
};

} // namespace lf::lfa
