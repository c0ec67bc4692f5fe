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
    out.append(h.kind == FileKind::Partial ? kPartialMagic : kMagic);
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
    out.zeros(16); // reserved
    if (h.minor >= 1) {
        out.u64(h.codedMapsOffset);
        out.u64(h.codedMapsSize);
        out.u64(h.shardOffset);
        out.u64(h.shardSize);
    }
    if (h.minor >= 2) {
        out.u64(h.viewDisparityOffset);
        out.u64(h.viewDisparitySize);
    }
    out.zeros(h.headerSize - out.size()); // reserved to the declared size
    out.patchU32(kHeaderCrcOffset, crc32(out.bytes()));
    return std::move(out.bytes());
}

Header decodeHeader(std::span<const std::uint8_t> bytes, std::uint64_t fileSize, const std::string& name,
                    FileKind expected) {
    const bool partial = expected == FileKind::Partial;
    if (fileSize < 16 || bytes.size() < 16) {
        fail(Errc::BadAsset, name, ": not ", partial ? "a partial cook" : "an .lfa file", ": it is ",
             fileSize, " bytes, shorter than the header");
    }
    const auto magicIs = [&bytes](const auto& magic) {
        return std::equal(magic.begin(), magic.end(), bytes.begin());
    };
    if (!partial && magicIs(kPartialMagic)) {
        fail(Errc::BadAsset, name,
             ": is a partial cook (one shard of a sharded cook), not an asset: join the parts with "
             "'lightfield cook --merge PARTS... OUT.lfa'");
    }
    if (partial && magicIs(kMagic)) {
        fail(Errc::BadAsset, name,
             ": is an .lfa asset, not a partial cook (lightfield cook --shard K/N writes those)");
    }
    if (!magicIs(partial ? kPartialMagic : kMagic)) {
        fail(Errc::BadAsset, name,
             partial ? ": not a partial cook: bad magic bytes (expected \\x89LFP\\r\\n\\x1a\\n)"
                     : ": not an .lfa file: bad magic bytes (expected \\x89LFA\\r\\n\\x1a\\n)");
    }
    ByteReader in(bytes, name + ": header");
    in.skip(kMagic.size(), "magic");
    Header h;
    h.kind = expected;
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
    // A minor this reader knows has its exact header; a newer one may be longer (it only appends).
    const bool knownMinor = h.minor <= kMinorVersion;
    const std::uint32_t minorHeader = h.minor == 0   ? kHeaderSizeV1_0
                                      : h.minor == 1 ? kHeaderSizeV1_1
                                                     : kHeaderSize;
    if (h.headerSize < minorHeader || h.headerSize > kMaxHeaderSize ||
        (knownMinor && h.headerSize != minorHeader)) {
        fail(Errc::BadAsset, name, ": header size ", h.headerSize, " is invalid for version ", h.major, ".",
             h.minor, " (expected ", minorHeader, knownMinor ? "" : concat(" to ", kMaxHeaderSize), ")");
    }
    if (partial && h.minor < 1) {
        fail(Errc::BadAsset, name, ": partial cooks exist from version 1.1, this one says ", h.major, ".",
             h.minor);
    }
    if (h.headerSize > fileSize || h.headerSize > bytes.size()) {
        fail(Errc::BadAsset, name, ": truncated: the file is ", fileSize, " bytes, shorter than its ",
             h.headerSize, "-byte header");
    }
    const std::uint32_t storedCrc = in.u32("header CRC");
    if (!checksumMatchesWithFieldZeroed(bytes.first(h.headerSize), kHeaderCrcOffset, storedCrc)) {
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
    in.skip(16, "reserved");
    if (h.minor >= 1) {
        h.codedMapsOffset = in.u64("coded focus maps offset");
        h.codedMapsSize = in.u64("coded focus maps size");
        h.shardOffset = in.u64("shard section offset");
        h.shardSize = in.u64("shard section size");
    }
    if (h.minor >= 2) {
        h.viewDisparityOffset = in.u64("view-disparity offset");
        h.viewDisparitySize = in.u64("view-disparity size");
    }

    if (h.fileSize != fileSize) {
        fail(Errc::BadAsset, name,
             fileSize < h.fileSize ? ": truncated: " : ": trailing data: ", "the header says the file is ",
             h.fileSize, " bytes, it is ", fileSize);
    }
    const std::uint32_t knownFlags = h.minor == 0 ? kFlagFocusMaps
                                                  : kFlagFocusMaps | kFlagCodedFocusMaps |
                                                        (partial ? kFlagShard : 0u) |
                                                        (h.minor >= 2 ? kFlagViewDisparity : 0u);
    if (knownMinor && (h.flags & ~knownFlags) != 0) {
        fail(Errc::BadAsset, name, ": unknown header flags 0x", std::hex, h.flags, " for ",
             partial ? "a partial cook" : "an asset", " of version ", std::dec, h.major, ".", h.minor);
    }
    if (partial && (h.flags & kFlagShard) == 0) {
        fail(Errc::BadAsset, name, ": a partial cook without its shard section (flag bit 2)");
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
        (knownMinor && h.indexEntrySize != kIndexEntrySize)) {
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
    std::uint64_t end = h.headerSize;
    requireSection(name, "metadata", h.metadataOffset, h.metadataSize, end, fileSize);
    requireSection(name, "index", h.indexOffset, h.indexCompressedSize, end, fileSize);
    requireSection(name, "packet section", h.packetsOffset, h.packetsSize, end, fileSize);
    // The optional sections, each present exactly when its flag is set, in this order after the packets.
    const struct {
        std::uint32_t flag;
        const char* section;
        std::uint64_t offset;
        std::uint64_t size;
    } optional[] = {
        {kFlagFocusMaps, "focus-map section", h.focusMapsOffset, h.focusMapsSize},
        {kFlagCodedFocusMaps, "coded focus-map section", h.codedMapsOffset, h.codedMapsSize},
        {kFlagViewDisparity, "view-disparity section", h.viewDisparityOffset, h.viewDisparitySize},
        {kFlagShard, "shard section", h.shardOffset, h.shardSize}};
    for (const auto& o : optional) {
        const bool flagged = (h.flags & o.flag) != 0;
        if (flagged != (o.size != 0)) {
            fail(Errc::BadAsset, name, ": the ", o.section, " flag and the ", o.section, " size (", o.size,
                 ") disagree");
        }
        if (flagged) {
            requireSection(name, o.section, o.offset, o.size, end, fileSize);
        } else if (o.offset != 0) {
            fail(Errc::BadAsset, name, ": ", o.section, " offset ", o.offset, " given without a ", o.section);
        }
    }
    return h;
}

} // namespace lf::lfa
