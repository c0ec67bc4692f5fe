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

struct Header {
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
    std::uint64_t focusMapsOffset = 0;
    std::uint64_t focusMapsSize = 0;
};

// Byte offset of the header CRC field (computed with the field itself zero).
inline constexpr std::size_t kHeaderCrcOffset = 16;

std::vector<std::uint8_t> encodeHeader(const Header& header);
// `bytes` holds the first bytes of the file (at least the header's declared size when the file is that
// long); `fileSize` is the real size. Checks magic, version, CRC, sizes and that every section lies inside
// the file, in order, without overlapping.
Header decodeHeader(std::span<const std::uint8_t> bytes, std::uint64_t fileSize, const std::string& name);

std::vector<std::uint8_t> encodeMetadata(const Metadata& metadata);
// `minor` is the file's minor version: a newer one may carry trailing fields, which are skipped.
Metadata decodeMetadata(std::span<const std::uint8_t> bytes, std::uint16_t minor, const std::string& name);

// The uncompressed index (entries in decode order; offsets from the start of the packet section).
std::vector<std::uint8_t> encodeIndex(std::span<const PacketEntry> entries);
// Decodes and validates the entries against the metadata and the packet section: offsets inside it,
// sizes bounded, valid frame types, views and times inside the grid, dependencies on earlier packets,
// and one packet per view and time frame.
std::vector<PacketEntry> decodeIndex(std::span<const std::uint8_t> bytes, const Header& header,
                                     const Metadata& metadata, const std::string& name);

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

} // namespace lf::lfa
