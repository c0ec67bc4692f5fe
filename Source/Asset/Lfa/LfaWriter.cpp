#include "Asset/Lfa/LfaWriter.hpp"

#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaReader.hpp"
#include "Asset/Lfa/LfaSections.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

namespace lf::lfa {

namespace {

void requireConsistent(const Contents& c) {
    const GridMetadata& g = c.metadata.grid;
    const codec::StreamDescription& s = c.metadata.stream;
    if (g.flipColumns || g.flipRows) {
        fail(Errc::InvalidArgument,
             ".lfa writer: the grid must be in the DESIGN order (no flips); reorder the views first");
    }
    if (s.width != g.width || s.height != g.height) {
        fail(Errc::InvalidArgument, ".lfa writer: the stream is ", s.width, " x ", s.height,
             " px, the views ", g.width, " x ", g.height);
    }
    for (const codec::EncodedPacket& packet : c.packets) {
        if (packet.info.size != 0 && packet.info.size != packet.bytes.size()) {
            fail(Errc::InvalidArgument, ".lfa writer: packet of view ", packet.info.view, " holds ",
                 packet.bytes.size(), " bytes, its info says ", packet.info.size);
        }
        if (packet.bytes.size() > kMaxPacketSize) {
            fail(Errc::InvalidArgument, ".lfa writer: packet of view ", packet.info.view, " is ",
                 packet.bytes.size(), " bytes, more than the limit of ", kMaxPacketSize);
        }
    }
}

} // namespace

std::vector<std::uint8_t> serialize(const Contents& contents) {
    requireConsistent(contents);
    const GridMetadata& grid = contents.metadata.grid;
    const std::vector<std::uint8_t> metadata = encodeMetadata(contents.metadata);

    Header header;
    header.kind = contents.shard ? FileKind::Partial : FileKind::Asset;
    // The oldest minor that holds the contents: a file without per-view disparity stays 1.1, which every 1.1
    // reader reads whole.
    header.minor = contents.viewDisparity ? kMinorVersion : 1;
    header.headerSize = contents.viewDisparity ? kHeaderSize : kHeaderSizeV1_1;
    header.metadataOffset = header.headerSize;
    header.metadataSize = std::uint32_t(metadata.size());
    header.metadataCrc = crc32(metadata);
    header.packetCount = std::uint32_t(contents.packets.size());
    header.indexUncompressedSize = header.packetCount * kIndexEntrySize;
    header.indexOffset = header.metadataOffset + metadata.size();
    std::vector<PacketEntry> entries;
    std::uint64_t offset = 0; // from the start of the packet section
    for (const codec::EncodedPacket& packet : contents.packets) {
        entries.push_back({offset, std::uint32_t(packet.bytes.size()), crc32(packet.bytes), packet.info});
        offset += packet.bytes.size();
    }
    const std::vector<std::uint8_t> index = deflate(encodeIndex(entries));
    header.indexCompressedSize = std::uint32_t(index.size());
    header.indexCrc = crc32(index);
    header.packetsOffset = header.indexOffset + index.size();
    header.packetsSize = offset;

    // The optional sections after the packets, in the format's order.
    std::vector<std::uint8_t> tail;
    const auto place = [&](std::uint32_t flag, std::vector<std::uint8_t> bytes, std::uint64_t& sectionOffset,
                           std::uint64_t& sectionSize) {
        header.flags |= flag;
        sectionOffset = header.packetsOffset + header.packetsSize + tail.size();
        sectionSize = bytes.size();
        tail.insert(tail.end(), bytes.begin(), bytes.end());
    };
    if (contents.focusMaps) {
        place(kFlagFocusMaps, encodeFocusMaps(*contents.focusMaps, grid), header.focusMapsOffset,
              header.focusMapsSize);
    }
    if (contents.codedMaps) {
        place(kFlagCodedFocusMaps, encodeCodedMaps(*contents.codedMaps, grid), header.codedMapsOffset,
              header.codedMapsSize);
    }
    if (contents.viewDisparity) {
        place(kFlagViewDisparity,
              encodeCodedMaps(*contents.viewDisparity, grid, CodedMapSection::ViewDisparity),
              header.viewDisparityOffset, header.viewDisparitySize);
    }
    if (contents.shard) {
        place(kFlagShard, encodeShardSection(*contents.shard), header.shardOffset, header.shardSize);
    }
    header.fileSize = header.packetsOffset + header.packetsSize + tail.size();

    std::vector<std::uint8_t> file = encodeHeader(header);
    file.insert(file.end(), metadata.begin(), metadata.end());
    file.insert(file.end(), index.begin(), index.end());
    for (const codec::EncodedPacket& packet : contents.packets) {
        file.insert(file.end(), packet.bytes.begin(), packet.bytes.end());
    }
    file.insert(file.end(), tail.begin(), tail.end());

    // What we wrote must be what we read: the reader's full validation, checksums included.
    const Reader check = contents.shard ? Reader::partialFromBytes(file, ".lfa writer output")
                                        : Reader::fromBytes(file, ".lfa writer output");
    for (std::uint32_t i = 0; i < check.packetCount(); ++i) {
        check.packet(i);
    }
    if (check.hasCodedFocusMaps()) {
        for (std::uint32_t i = 0; i < check.codedFocusMaps().packets.size(); ++i) {
            check.codedMapPacket(i);
        }
    }
    if (check.hasViewDisparity()) {
        for (std::uint32_t i = 0; i < check.viewDisparity().packets.size(); ++i) {
            check.viewDisparityPacket(i);
        }
    }
    return file;
}

void writeFile(const std::filesystem::path& path, const Contents& contents) {
    writeFileAtomically(path, serialize(contents));
}

} // namespace lf::lfa
