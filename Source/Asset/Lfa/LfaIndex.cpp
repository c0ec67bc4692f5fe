// The .lfa packet index (docs/asset-format.md, "Index"): one fixed-size entry per packet in decode
// order, Deflate-compressed in the file. Decoding validates every entry against the metadata, so the
// decoder only ever sees a dependency graph it can walk: earlier packets only, no cycles, no holes.
#include "Asset/Lfa/LfaBytes.hpp"
#include "Asset/Lfa/LfaSections.hpp"

#include <algorithm>

namespace lf::lfa {

std::vector<std::uint8_t> encodeIndex(std::span<const PacketEntry> entries) {
    ByteWriter out;
    for (const PacketEntry& e : entries) {
        out.u64(e.offset);
        out.u32(e.size);
        out.u32(e.crc32);
        out.u8(std::uint8_t(e.info.type));
        out.zeros(3);
        out.u32(e.info.view);
        out.u32(e.info.time);
        out.i32(e.info.dependsOn);
    }
    return std::move(out.bytes());
}

std::vector<PacketEntry> decodeIndex(std::span<const std::uint8_t> bytes, const Header& header,
                                     const Metadata& metadata, const std::string& name,
                                     const std::vector<bool>* partViews) {
    using codec::FrameType;
    const std::uint32_t views = std::uint32_t(metadata.grid.viewCount());
    if (partViews && partViews->size() != views) {
        fail(Errc::InvalidArgument, name,
             ": index: the part's view list does not match the grid"); // a caller's error
    }
    const std::uint64_t present =
        partViews ? std::uint64_t(std::count(partViews->begin(), partViews->end(), true)) : views;
    const std::uint64_t expected = present * metadata.timeFrames;
    if (header.packetCount != expected) {
        if (partViews) {
            fail(Errc::BadAsset, name, ": index has ", header.packetCount,
                 " packets, the part's shard section lists ", present, " views (with the reference)");
        }
        fail(Errc::BadAsset, name, ": index has ", header.packetCount, " packets, the ",
             metadata.grid.columns, " x ", metadata.grid.rows, " grid with ", metadata.timeFrames,
             " time frame(s) needs ", expected);
    }
    std::vector<bool> seen(std::size_t(views) * metadata.timeFrames, false);
    std::vector<PacketEntry> entries(header.packetCount);
    for (std::uint32_t i = 0; i < header.packetCount; ++i) {
        const std::string block = concat(name, ": index entry ", i);
        ByteReader in(bytes.subspan(std::size_t(i) * header.indexEntrySize, header.indexEntrySize), block);
        PacketEntry& e = entries[i];
        e.offset = in.u64("offset");
        e.size = in.u32("size");
        e.crc32 = in.u32("CRC");
        const std::uint8_t type = in.u8("frame type");
        in.skip(3, "reserved");
        e.info.view = in.u32("view");
        e.info.time = in.u32("time");
        e.info.dependsOn = in.i32("depends on");
        e.info.size = e.size; // lets the decoder refuse a fetch of another length
        // Trailing bytes of a newer minor version's longer entries are skipped.
        if (type != std::uint8_t(FrameType::Intra) && type != std::uint8_t(FrameType::Predicted)) {
            fail(Errc::BadAsset, block, ": frame type ", int(type), " is unknown");
        }
        e.info.type = FrameType(type);
        if (e.size == 0 || e.size > kMaxPacketSize) {
            fail(Errc::BadAsset, block, ": packet size ", e.size, " is outside 1..", kMaxPacketSize);
        }
        if (e.offset > header.packetsSize || e.size > header.packetsSize - e.offset) {
            fail(Errc::BadAsset, block, ": packet (offset ", e.offset, ", ", e.size,
                 " bytes) lies outside the packet section of ", header.packetsSize,
                 " bytes (the file ends before it)");
        }
        if (e.info.view >= views) {
            fail(Errc::BadAsset, block, ": view ", e.info.view, " is outside the grid's ", views, " views");
        }
        if (partViews && !(*partViews)[e.info.view]) {
            fail(Errc::BadAsset, block, ": view ", e.info.view, " is not one the part's shard section lists");
        }
        if (e.info.time >= metadata.timeFrames) {
            fail(Errc::BadAsset, block, ": time ", e.info.time, " is outside the ", metadata.timeFrames,
                 " time frame(s)");
        }
        const bool intra = e.info.type == FrameType::Intra;
        if (intra ? e.info.dependsOn != -1 : (e.info.dependsOn < 0 || std::uint32_t(e.info.dependsOn) >= i)) {
            fail(Errc::BadAsset, block, ": depends on ", e.info.dependsOn,
                 intra ? ", but an intra packet depends on none (-1)" : ", which is not an earlier packet");
        }
        const std::size_t slot = std::size_t(e.info.time) * views + e.info.view;
        if (seen[slot]) {
            fail(Errc::BadAsset, block, ": view ", e.info.view, " at time ", e.info.time,
                 " has a second packet");
        }
        seen[slot] = true;
    }
    return entries;
}

} // namespace lf::lfa
