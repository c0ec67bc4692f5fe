// The .lfa header (docs/asset-format.md, "Header"): fixed fields, CRC-32, and the section layout check.
#include "Asset/Lfa/LfaBytes.hpp"
#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaSections.hpp"

#include <algorithm>

namespace lf::lfa {

namespace {

// Sections follow each other in file order; `end` is where the previous one ended.
void requireSection(const std::string& name, const char* section, std::uint64_t offset, std::uint64_t size,
                    std::uint64_t& end, std::uint64_t fileSize) {
    if (offset < end) {
        fail(Errc::BadAsset, name, ": ", section, " offset ", offset,
             " overlaps the section before it (which ends at ", end, ")");
    }
    if (offset > fileSize || size > fileSize - offset) {
        fail(Errc::BadAsset, name, ": ", section, " (offset ", offset, ", ", size,
             " bytes) lies outside the file of ", fileSize, " bytes");
    }
    end = offset + size;
}

} // namespace

std::vector<std::uint8_t> encodeHeader(const Header& h) {
    ByteWriter out;
    out.append(kMagic);
    out.u16(h.major);
    out.u16(h.minor);
    out.u32(h.headerSize);
    out.u32(0); // CRC, patched below
    out.u32(h.flags);
    out.u64(h.fileSize);
    out.u64(h.metadataOffset);
    out.u32(h.metadataSize);
    out.u32(h.metadataCrc);
    out.u64(h.indexOffset);
    out.u32(h.indexCompressedSize);
    out.u32(h.indexUncompressedSize);
    out.u32(h.indexCrc);
    out.u32(h.packetCount);
    out.u32(h.indexEntrySize);
    out.u32(0); // reserved
    out.u64(h.packetsOffset);
    out.u64(h.packetsSize);
    out.u64(h.focusMapsOffset);
    out.u64(h.focusMapsSize);
    out.zeros(h.headerSize - out.size()); // reserved to the declared size
    out.patchU32(kHeaderCrcOffset, crc32(out.bytes()));
    return std::move(out.bytes());
}

Header decodeHeader(std::span<const std::uint8_t> bytes, std::uint64_t fileSize, const std::string& name) {
    if (fileSize < 16 || bytes.size() < 16) {
        fail(Errc::BadAsset, name, ": not an .lfa file: it is ", fileSize, " bytes, shorter than the header");
    }
    if (!std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) {
        fail(Errc::BadAsset, name, ": not an .lfa file: bad magic bytes (expected \\x89LFA\\r\\n\\x1a\\n)");
    }
    ByteReader in(bytes, name + ": header");
    in.skip(kMagic.size(), "magic");
    Header h;
    h.major = in.u16("major version");
    h.minor = in.u16("minor version");
    if (h.major > kMajorVersion) {
        fail(Errc::Unsupported, name, ": format version ", h.major, ".", h.minor,
             " is newer than this reader (", kMajorVersion, ".", kMinorVersion,
             "): a new major version is not readable by this build; update lightfield or "
             "re-cook the asset");
    }
    if (h.major < kMajorVersion) {
        fail(Errc::Unsupported, name, ": format version ", h.major, ".", h.minor,
             " is not supported (this reader reads ", kMajorVersion, ".x)");
    }
    h.headerSize = in.u32("header size");
    const bool exactMinor = h.minor == kMinorVersion;
    if (h.headerSize < kHeaderSize || h.headerSize > kMaxHeaderSize ||
        (exactMinor && h.headerSize != kHeaderSize)) {
        fail(Errc::BadAsset, name, ": header size ", h.headerSize, " is invalid for version ", h.major, ".",
             h.minor, " (expected ", kHeaderSize, exactMinor ? "" : concat(" to ", kMaxHeaderSize), ")");
    }
    if (h.headerSize > fileSize || h.headerSize > bytes.size()) {
        fail(Errc::BadAsset, name, ": truncated: the file is ", fileSize, " bytes, shorter than its ",
             h.headerSize, "-byte header");
    }
    const std::uint32_t storedCrc = in.u32("header CRC");
    std::vector<std::uint8_t> zeroed(bytes.begin(), bytes.begin() + h.headerSize);
    std::fill_n(zeroed.begin() + kHeaderCrcOffset, 4, 0);
    if (!checksumMatches(zeroed, storedCrc)) {
        fail(Errc::BadAsset, name, ": header checksum mismatch (the header is corrupt)");
    }
    h.flags = in.u32("flags");
    h.fileSize = in.u64("file size");
    h.metadataOffset = in.u64("metadata offset");
    h.metadataSize = in.u32("metadata size");
    h.metadataCrc = in.u32("metadata CRC");
    h.indexOffset = in.u64("index offset");
    h.indexCompressedSize = in.u32("index compressed size");
    h.indexUncompressedSize = in.u32("index size");
    h.indexCrc = in.u32("index CRC");
    h.packetCount = in.u32("packet count");
    h.indexEntrySize = in.u32("index entry size");
    in.skip(4, "reserved");
    h.packetsOffset = in.u64("packets offset");
    h.packetsSize = in.u64("packets size");
    h.focusMapsOffset = in.u64("focus maps offset");
    h.focusMapsSize = in.u64("focus maps size");

    if (h.fileSize != fileSize) {
        fail(Errc::BadAsset, name,
             fileSize < h.fileSize ? ": truncated: " : ": trailing data: ", "the header says the file is ",
             h.fileSize, " bytes, it is ", fileSize);
    }
    if (exactMinor && (h.flags & ~kFlagFocusMaps) != 0) {
        fail(Errc::BadAsset, name, ": unknown header flags 0x", std::hex, h.flags);
    }
    if (h.metadataSize > kMaxMetadataSize) {
        fail(Errc::BadAsset, name, ": metadata size ", h.metadataSize, " is more than the limit of ",
             kMaxMetadataSize, " bytes");
    }
    if (h.indexCompressedSize > kMaxIndexCompressedSize) {
        fail(Errc::BadAsset, name, ": compressed index size ", h.indexCompressedSize,
             " is more than the limit of ", kMaxIndexCompressedSize, " bytes");
    }
    if (h.indexEntrySize < kIndexEntrySize || h.indexEntrySize > kMaxIndexEntrySize ||
        (exactMinor && h.indexEntrySize != kIndexEntrySize)) {
        fail(Errc::BadAsset, name, ": index entry size ", h.indexEntrySize, " is invalid (expected ",
             kIndexEntrySize, ")");
    }
    const std::uint64_t maxPackets = std::uint64_t(kMaxGridSide) * kMaxGridSide * kMaxTimeFrames;
    if (h.packetCount == 0 || h.packetCount > maxPackets) {
        fail(Errc::BadAsset, name, ": packet count ", h.packetCount, " is outside 1..", maxPackets);
    }
    if (std::uint64_t(h.packetCount) * h.indexEntrySize != h.indexUncompressedSize) {
        fail(Errc::BadAsset, name, ": index size ", h.indexUncompressedSize, " does not match ",
             h.packetCount, " entries of ", h.indexEntrySize, " bytes");
    }
    const bool hasMaps = (h.flags & kFlagFocusMaps) != 0;
    if (hasMaps != (h.focusMapsSize != 0)) {
        fail(Errc::BadAsset, name, ": the focus-map flag and the focus-map section size (", h.focusMapsSize,
             ") disagree");
    }
    std::uint64_t end = h.headerSize;
    requireSection(name, "metadata", h.metadataOffset, h.metadataSize, end, fileSize);
    requireSection(name, "index", h.indexOffset, h.indexCompressedSize, end, fileSize);
    requireSection(name, "packet section", h.packetsOffset, h.packetsSize, end, fileSize);
    if (hasMaps) {
        requireSection(name, "focus-map section", h.focusMapsOffset, h.focusMapsSize, end, fileSize);
    } else if (h.focusMapsOffset != 0) {
        fail(Errc::BadAsset, name, ": focus-map offset ", h.focusMapsOffset,
             " given without a focus-map section");
    }
    return h;
}

} // namespace lf::lfa
