#pragma once
// Encoding and validated decoding of each .lfa block (docs/asset-format.md): header, metadata, index,
// focus maps. The writer and the reader share these, so the bytes have one definition. `name` is the
// file name used as the prefix of every error message.
#include "Asset/Lfa/LfaFormat.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lf::lfa {

// Which kind of file the magic says it is.
enum class FileKind { Asset, Partial };

struct Header {
    FileKind kind = FileKind::Asset;
    std::uint16_t major = kMajorVersion;
    std::uint16_t minor = kMinorVersion;
    std::uint32_t headerSize = kHeaderSize;
    std::uint32_t flags = 0;
    std::uint64_t fileSize = 0;
    std::uint64_t metadataOffset = 0;
    std::uint32_t metadataSize = 0;
    std::uint32_t metadataCrc = 0;
    std::uint64_t indexOffset = 0;
    std::uint32_t indexCompressedSize = 0;
    std::uint32_t indexUncompressedSize = 0;
    std::uint32_t indexCrc = 0;
    std::uint32_t packetCount = 0;
    std::uint32_t indexEntrySize = kIndexEntrySize;
    std::uint64_t packetsOffset = 0;
    std::uint64_t packetsSize = 0;
    std::uint64_t focusMapsOffset = 0; // float32 maps (1.0)
    std::uint64_t focusMapsSize = 0;
    std::uint64_t codedMapsOffset = 0; // 1.1
    std::uint64_t codedMapsSize = 0;
    std::uint64_t shardOffset = 0; // 1.1, partial cooks
    std::uint64_t shardSize = 0;
    std::uint64_t viewDisparityOffset = 0; // 1.2
    std::uint64_t viewDisparitySize = 0;
};

// Byte offset of the header CRC field (computed with the field itself zero).
inline constexpr std::size_t kHeaderCrcOffset = 16;

// A 1.0 header (minor 0, 128 bytes) ends before the 1.1 fields, a 1.1 header (160 bytes) before the 1.2
// fields; the writer writes 1.1, or 1.2 for a file with a view-disparity section.
std::vector<std::uint8_t> encodeHeader(const Header& header);
// `bytes` holds the first bytes of the file (at least the header's declared size when the file is that
// long); `fileSize` is the real size. Checks magic (the kind expected; the other kind is refused by name),
// version, CRC, sizes and that every section lies inside the file, in order, without overlapping.
Header decodeHeader(std::span<const std::uint8_t> bytes, std::uint64_t fileSize, const std::string& name,
                    FileKind expected = FileKind::Asset);

std::vector<std::uint8_t> encodeMetadata(const Metadata& metadata);
// `minor` is the file's minor version: a newer one may carry trailing fields, which are skipped.
Metadata decodeMetadata(std::span<const std::uint8_t> bytes, std::uint16_t minor, const std::string& name);

// The uncompressed index (entries in decode order; offsets from the start of the packet section).
std::vector<std::uint8_t> encodeIndex(std::span<const PacketEntry> entries);
// Decodes and validates the entries against the metadata and the packet section: offsets inside it,
// sizes bounded, valid frame types, views and times inside the grid, dependencies on earlier packets,
// and one packet per view and time frame.
// `partViews` (a partial cook: the reference and its shard's views) narrows "every view" to those views.
std::vector<PacketEntry> decodeIndex(std::span<const std::uint8_t> bytes, const Header& header,
                                     const Metadata& metadata, const std::string& name,
                                     const std::vector<bool>* partViews = nullptr);

// A partial cook's shard section, with its own CRC. Decoding checks it against the grid: K in 1..N, views
// ascending inside the grid and not the reference, cells ascending inside the grid's cells, exact size.
std::vector<std::uint8_t> encodeShardSection(const ShardInfo& shard);
ShardInfo decodeShardSection(std::span<const std::uint8_t> bytes, const GridMetadata& grid,
                             std::uint32_t referenceView, const std::string& name);

// The whole focus-map section; offsets inside it are relative to its start.
std::vector<std::uint8_t> encodeFocusMaps(const FocusMaps& maps, const GridMetadata& grid);

// The focus-map section's table, validated against the grid and the section size.
struct FocusMapTable {
    int cellColumns = 0;
    int cellRows = 0;
    int width = 0;
    int height = 0;
    struct Entry {
        std::uint64_t offset = 0; // from the start of the section
        std::uint32_t size = 0;
        std::uint32_t crc32 = 0;
    };
    std::vector<Entry> entries; // row-major cells
};
// Bytes at the start of the section that hold the header and the table of a grid's cells.
std::size_t focusMapTableSize(const GridMetadata& grid);
// `table` is the first focusMapTableSize(grid) bytes of a section of `sectionSize` bytes.
FocusMapTable decodeFocusMapTable(std::span<const std::uint8_t> table, std::uint64_t sectionSize,
                                  const GridMetadata& grid, const std::string& name);
// One cell's map from its verified compressed bytes.
ImageF decodeFocusMap(std::span<const std::uint8_t> compressed, const FocusMapTable& table,
                      const std::string& what);

// The two sections that hold a CodedMaps stream share one layout (docs/asset-format.md, "Coded focus-map
// section" and "View-disparity section"): a header, the map stream's codec private data, a table of its
// packets (offsets from the section start) and the packets. They differ in what a map is of (a grid cell or
// a view), in bytes 26..27 (reserved for focus maps; bit depth and divisor for view disparity) and in their
// names in messages.
enum class CodedMapSection { FocusMaps, ViewDisparity };

std::vector<std::uint8_t> encodeCodedMaps(const CodedMaps& maps, const GridMetadata& grid,
                                          CodedMapSection section = CodedMapSection::FocusMaps);

struct CodedMapTable {
    CodedMaps maps; // packets' bytes empty; their infos filled
    struct Entry {
        std::uint64_t offset = 0; // from the start of the section
        std::uint32_t size = 0;
        std::uint32_t crc32 = 0;
    };
    std::vector<Entry> entries; // per packet, decode order
    std::vector<std::int32_t>
        packetOfItem; // per cell or view: -1 where the file holds no map of it (a partial)
};
// The most bytes the header, private data and table of a grid's section take: what a reader reads first.
std::size_t codedMapTableBound(const GridMetadata& grid,
                               CodedMapSection section = CodedMapSection::FocusMaps);
// `bytes` is the start of a section of `sectionSize` bytes (at least its table). Checks the header against
// the grid (cells or views, map size within the view size — view disparity: the view size / its divisor —, a
// finite MIN < MAX, codec, chroma, bit depth), the private data, the table CRC, and every entry: inside the
// section, the reference map's intra packet first, then P-frames of distinct maps in ascending order; with
// `partItems` (a partial cook's cells or views), exactly those (and the reference), otherwise every one.
CodedMapTable decodeCodedMaps(std::span<const std::uint8_t> bytes, std::uint64_t sectionSize,
                              const GridMetadata& grid, const std::vector<std::uint32_t>* partItems,
                              const std::string& name, CodedMapSection section = CodedMapSection::FocusMaps);

} // namespace lf::lfa
