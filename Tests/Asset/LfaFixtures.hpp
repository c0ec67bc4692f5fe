#pragma once
// .lfa contents with synthetic packets (no codec needed) and a file builder with hooks that tamper with
// one field while keeping every other field and checksum valid, so each corruption test reaches the
// check it targets.
#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaFormat.hpp"
#include "Asset/Lfa/LfaSections.hpp"
#include "Core/Error.hpp"

#include <algorithm>
#include <functional>

namespace lf::test {

// A columns x rows single-I stream: the centre view intra, every other view predicted from it. Packet
// bytes are a pattern of the view index, lengths vary, so offsets and CRCs differ per packet.
inline lfa::Contents syntheticContents(int columns = 3, int rows = 2, bool withFocusMaps = false) {
    lfa::Contents c;
    GridMetadata& g = c.metadata.grid;
    g.columns = columns;
    g.rows = rows;
    g.width = 16;
    g.height = 8;
    g.spacingX = 0.02;
    g.spacingY = 0.025;
    g.fovX = 0.7;
    g.d0 = 1.25;
    g.focusRange = FocusRange{-1.5f, 2.0f};
    codec::StreamDescription& s = c.metadata.stream;
    s.width = g.width;
    s.height = g.height;
    s.referenceView = std::uint32_t(columns * rows / 2);
    s.codecPrivate = {1, 2, 3, 4, 5};
    c.metadata.cookerVersion = "lightfield test";
    c.metadata.cookerParameters = "codec=vp9 scheme=single-i";
    const std::uint32_t reference = s.referenceView;
    auto packetFor = [](std::uint32_t view, codec::FrameType type, std::int32_t dependsOn) {
        codec::EncodedPacket p;
        p.info = {type, view, 0, dependsOn};
        for (std::uint32_t i = 0; i < 20 + view * 3; ++i) {
            p.bytes.push_back(std::uint8_t(view * 31 + i));
        }
        return p;
    };
    c.packets.push_back(packetFor(reference, codec::FrameType::Intra, -1));
    for (std::uint32_t v = 0; v < std::uint32_t(columns * rows); ++v) {
        if (v != reference) {
            c.packets.push_back(packetFor(v, codec::FrameType::Predicted, 0));
        }
    }
    if (withFocusMaps) {
        lfa::FocusMaps maps;
        maps.width = 4;
        maps.height = 2;
        for (int cell = 0; cell < (columns - 1) * (rows - 1); ++cell) {
            ImageF map(maps.width, maps.height, 1);
            for (std::size_t i = 0; i < map.data.size(); ++i) {
                map.data[i] = float(cell) + 0.25f * float(i);
            }
            maps.maps.push_back(map);
        }
        c.focusMaps = maps;
    }
    return c;
}

// Coded focus maps with synthetic packets for `contents`' grid (2 x 1 px maps, the reference cell first).
inline lfa::CodedFocusMaps syntheticCodedMaps(const GridMetadata& g, std::vector<std::uint32_t> cells = {}) {
    lfa::CodedFocusMaps maps;
    maps.codeMin = -1.5f;
    maps.codeMax = 2.0f;
    maps.stream.codec = codec::VideoCodec::Vp9;
    maps.stream.width = 4;
    maps.stream.height = 2;
    maps.stream.range = codec::YuvRange::Full;
    maps.stream.referenceView = 0;
    const auto cellCount = std::uint32_t((g.columns - 1) * (g.rows - 1));
    if (cells.empty()) {
        for (std::uint32_t cell = 0; cell < cellCount; ++cell) {
            cells.push_back(cell);
        }
    }
    auto packetFor = [](std::uint32_t cell, codec::FrameType type) {
        codec::EncodedPacket p;
        p.info = {type, cell, 0, type == codec::FrameType::Intra ? -1 : 0};
        for (std::uint32_t i = 0; i < 10 + cell; ++i) {
            p.bytes.push_back(std::uint8_t(cell * 17 + i + 3));
        }
        p.info.size = std::uint32_t(p.bytes.size());
        return p;
    };
    maps.packets.push_back(packetFor(0, codec::FrameType::Intra));
    for (const std::uint32_t cell : cells) {
        if (cell != 0) {
            maps.packets.push_back(packetFor(cell, codec::FrameType::Predicted));
        }
    }
    return maps;
}

// A view-disparity section for `g` (lossless 8-bit maps at `divisor`, real packets): map of view v holds a
// ramp offset by v, and a "no geometry" corner (code 0). `views` empty: every view; else those and the
// reference (a partial's).
inline lfa::CodedMaps syntheticViewDisparity(const GridMetadata& g, std::uint32_t reference,
                                             std::vector<std::uint32_t> views = {}, int divisor = 1) {
    lfa::CodedMaps maps;
    maps.lossless = true;
    maps.codeMin = -2.0f;
    maps.codeMax = 2.5f;
    maps.divisor = divisor;
    maps.stream.width = (g.width + divisor - 1) / divisor;
    maps.stream.height = (g.height + divisor - 1) / divisor;
    maps.stream.bitDepth = 8;
    maps.stream.range = codec::YuvRange::Full;
    maps.stream.referenceView = reference;
    if (views.empty()) {
        for (std::uint32_t v = 0; v < std::uint32_t(g.viewCount()); ++v) {
            views.push_back(v);
        }
    }
    auto packetFor = [&](std::uint32_t view) {
        ImageF map(maps.stream.width, maps.stream.height, 1);
        for (int y = 0; y < map.height; ++y) {
            for (int x = 0; x < map.width; ++x) {
                map.data[std::size_t(y) * map.width + x] =
                    x == 0 && y == 0 ? -100.0f : -1.5f + 0.1f * float(x + y) + 0.05f * float(view);
            }
        }
        codec::EncodedPacket p;
        p.bytes = lfa::encodeLosslessMap(map, maps);
        p.info = {codec::FrameType::Intra, view, 0, -1, std::uint32_t(p.bytes.size())};
        return p;
    };
    maps.packets.push_back(packetFor(reference));
    for (const std::uint32_t view : views) {
        if (view != reference) {
            maps.packets.push_back(packetFor(view));
        }
    }
    return maps;
}

// A partial cook of syntheticContents(columns, rows): shard `index` of `count` holding `views` (not the
// reference) and, with maps, `cells`.
inline lfa::Contents syntheticPartial(int columns, int rows, std::uint32_t index, std::uint32_t count,
                                      const std::vector<std::uint32_t>& views,
                                      const std::vector<std::uint32_t>& cells = {}, bool withMaps = false) {
    lfa::Contents whole = syntheticContents(columns, rows);
    lfa::Contents part;
    part.metadata = whole.metadata;
    part.packets.push_back(whole.packets[0]);
    lfa::ShardInfo shard;
    shard.index = index;
    shard.count = count;
    shard.referenceHash = 0x1234;
    for (const codec::EncodedPacket& p : whole.packets) {
        if (std::find(views.begin(), views.end(), p.info.view) != views.end()) {
            part.packets.push_back(p);
            shard.views.push_back({p.info.view, 0x1000u + p.info.view});
        }
    }
    if (withMaps) {
        part.codedMaps =
            syntheticCodedMaps(whole.metadata.grid, cells.empty() ? std::vector<std::uint32_t>{0} : cells);
        shard.cells = cells;
    }
    part.shard = shard;
    return part;
}

// Hooks on the pieces of a file before they are laid out; each runs after the writer's values are set.
struct Tamper {
    std::function<void(std::vector<std::uint8_t>&)> metadata;    // encoded metadata bytes
    std::function<void(std::vector<lfa::PacketEntry>&)> entries; // index entries before encoding
    std::function<void(std::vector<std::uint8_t>&)> index;       // compressed index bytes
    std::function<void(lfa::Header&)> header;                    // last, before the header CRC
};

// The writer's layout (header, metadata, index, packets, focus maps) with every checksum recomputed
// after the hooks ran.
inline std::vector<std::uint8_t> buildFile(const lfa::Contents& c, const Tamper& tamper = {}) {
    using namespace lfa;
    std::vector<std::uint8_t> metadata = encodeMetadata(c.metadata);
    if (tamper.metadata) {
        tamper.metadata(metadata);
    }
    std::vector<PacketEntry> entries;
    std::vector<std::uint8_t> packets;
    for (const codec::EncodedPacket& p : c.packets) {
        entries.push_back({packets.size(), std::uint32_t(p.bytes.size()), lfa::crc32(p.bytes), p.info});
        packets.insert(packets.end(), p.bytes.begin(), p.bytes.end());
    }
    if (tamper.entries) {
        tamper.entries(entries);
    }
    std::vector<std::uint8_t> index = deflate(encodeIndex(entries));
    if (tamper.index) {
        tamper.index(index);
    }
    const std::vector<std::uint8_t> maps =
        c.focusMaps ? encodeFocusMaps(*c.focusMaps, c.metadata.grid) : std::vector<std::uint8_t>{};
    Header h;
    h.metadataOffset = kHeaderSize;
    h.metadataSize = std::uint32_t(metadata.size());
    h.metadataCrc = lfa::crc32(metadata);
    h.indexOffset = h.metadataOffset + metadata.size();
    h.indexCompressedSize = std::uint32_t(index.size());
    h.indexUncompressedSize = std::uint32_t(entries.size() * kIndexEntrySize);
    h.indexCrc = lfa::crc32(index);
    h.packetCount = std::uint32_t(entries.size());
    h.packetsOffset = h.indexOffset + index.size();
    h.packetsSize = packets.size();
    if (!maps.empty()) {
        h.flags = kFlagFocusMaps;
        h.focusMapsOffset = h.packetsOffset + h.packetsSize;
        h.focusMapsSize = maps.size();
    }
    h.fileSize = h.packetsOffset + h.packetsSize + maps.size();
    if (tamper.header) {
        tamper.header(h);
    }
    std::vector<std::uint8_t> file = encodeHeader(h);
    file.insert(file.end(), metadata.begin(), metadata.end());
    file.insert(file.end(), index.begin(), index.end());
    file.insert(file.end(), packets.begin(), packets.end());
    file.insert(file.end(), maps.begin(), maps.end());
    return file;
}

// An older minor's header in place of the current one: `minor`'s size, every section moved up to follow it
// (buildFile lays out the current header's size before the hook runs).
inline void olderHeader(lfa::Header& h, std::uint16_t minor, std::uint32_t headerSize) {
    const std::uint64_t shorter = lfa::kHeaderSize - headerSize;
    h.minor = minor;
    h.headerSize = headerSize;
    h.metadataOffset -= shorter;
    h.indexOffset -= shorter;
    h.packetsOffset -= shorter;
    if (h.focusMapsOffset != 0) {
        h.focusMapsOffset -= shorter;
    }
    h.fileSize -= shorter;
}

// Counts how many of the file's truncations and single-byte flips `readAll` (open and read every part)
// refuses with an lf::Error; the caller expects every one of them (every byte is under a checksum).
struct Refusals {
    std::size_t truncations = 0;
    std::size_t flips = 0;
};
inline Refusals refusedCorruptions(const std::vector<std::uint8_t>& file,
                                   const std::function<void(std::vector<std::uint8_t>)>& readAll,
                                   std::size_t truncationStep = 1) {
    Refusals refused;
    for (std::size_t size = 0; size < file.size(); size += truncationStep) {
        try {
            readAll(std::vector<std::uint8_t>(file.begin(), file.begin() + std::ptrdiff_t(size)));
        } catch (const Error&) {
            ++refused.truncations;
        }
    }
    for (std::size_t i = 0; i < file.size(); ++i) {
        std::vector<std::uint8_t> flipped = file;
        flipped[i] ^= 0x5a;
        try {
            readAll(std::move(flipped));
        } catch (const Error&) {
            ++refused.flips;
        }
    }
    return refused;
}

// Overwrites a little-endian u32 at `offset`.
inline void putU32(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint32_t value) {
    for (int i = 0; i < 4; ++i) {
        bytes[offset + i] = std::uint8_t(value >> (8 * i));
    }
}

} // namespace lf::test
