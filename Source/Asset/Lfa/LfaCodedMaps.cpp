// The coded focus-map section (docs/asset-format.md, "Coded focus-map section"): the cells' maps as 8-bit
// codes in a grey single-I video stream, each packet with its own CRC, so a node loads the cells it needs.
#include "Asset/Lfa/LfaBytes.hpp"
#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaSections.hpp"

#include <algorithm>
#include <cmath>

namespace lf::lfa {

namespace {

constexpr std::size_t kTableCrcOffset = 36;

std::uint32_t cellCount(const GridMetadata& grid) {
    return std::uint32_t((grid.columns - 1) * (grid.rows - 1));
}

} // namespace

std::vector<std::uint8_t> encodeCodedMaps(const CodedFocusMaps& maps, const GridMetadata& grid) {
    const codec::StreamDescription& s = maps.stream;
    if (s.width < 1 || s.height < 1 || s.width > grid.width || s.height > grid.height) {
        fail(Errc::InvalidArgument, "coded focus maps: map size ", s.width, " x ", s.height,
             " must be within the view size ", grid.width, " x ", grid.height);
    }
    if (!std::isfinite(maps.codeMin) || !std::isfinite(maps.codeMax) || !(maps.codeMin < maps.codeMax)) {
        fail(Errc::InvalidArgument, "coded focus maps: code range ", maps.codeMin, " .. ", maps.codeMax,
             " is not a finite MIN < MAX");
    }
    if (maps.packets.empty() || maps.packets.front().info.type != codec::FrameType::Intra ||
        maps.packets.front().info.view != s.referenceView) {
        fail(Errc::InvalidArgument,
             "coded focus maps: the first packet must be the reference cell's intra frame");
    }
    ByteWriter out;
    out.u32(std::uint32_t(grid.columns - 1));
    out.u32(std::uint32_t(grid.rows - 1));
    out.u32(std::uint32_t(s.width));
    out.u32(std::uint32_t(s.height));
    out.f32(maps.codeMin);
    out.f32(maps.codeMax);
    out.u8(std::uint8_t(s.codec));
    out.u8(std::uint8_t(s.chroma));
    out.zeros(2);
    out.u32(s.referenceView);
    out.u32(std::uint32_t(maps.packets.size()));
    out.u32(0); // table CRC, patched below
    out.blob(s.codecPrivate);
    std::uint64_t offset = out.size() + maps.packets.size() * kCodedMapEntrySize;
    for (const codec::EncodedPacket& packet : maps.packets) {
        out.u64(offset);
        out.u32(std::uint32_t(packet.bytes.size()));
        out.u32(crc32(packet.bytes));
        out.u32(packet.info.view);
        out.u8(std::uint8_t(packet.info.type));
        out.zeros(3);
        offset += packet.bytes.size();
    }
    out.patchU32(kTableCrcOffset, crc32(out.bytes()));
    for (const codec::EncodedPacket& packet : maps.packets) {
        out.append(packet.bytes);
    }
    return std::move(out.bytes());
}

std::size_t codedMapTableBound(const GridMetadata& grid) {
    return kCodedMapHeaderSize + 4 + kMaxBlobSize + std::size_t(cellCount(grid)) * kCodedMapEntrySize;
}

CodedMapTable decodeCodedMaps(std::span<const std::uint8_t> bytes, std::uint64_t sectionSize,
                              const GridMetadata& grid, const std::vector<std::uint32_t>* partCells,
                              const std::string& name) {
    using codec::FrameType;
    ByteReader in(bytes, name + ": coded focus-map section");
    CodedMapTable t;
    CodedFocusMaps& m = t.maps;
    codec::StreamDescription& s = m.stream;
    const std::uint32_t cells = cellCount(grid);
    const std::uint32_t cellColumns = in.u32("cell columns");
    const std::uint32_t cellRows = in.u32("cell rows");
    if (cellColumns != std::uint32_t(grid.columns - 1) || cellRows != std::uint32_t(grid.rows - 1)) {
        fail(Errc::BadAsset, in.block(), ": ", cellColumns, " x ", cellRows, " cells do not match the ",
             grid.columns, " x ", grid.rows, " grid");
    }
    const std::uint32_t width = in.u32("map width");
    const std::uint32_t height = in.u32("map height");
    if (width < 1 || height < 1 || width > std::uint32_t(grid.width) || height > std::uint32_t(grid.height)) {
        fail(Errc::BadAsset, in.block(), ": map size ", width, " x ", height,
             " must be within the view size ", grid.width, " x ", grid.height);
    }
    m.codeMin = in.f32("code min");
    m.codeMax = in.f32("code max");
    if (!std::isfinite(m.codeMin) || !std::isfinite(m.codeMax) || !(m.codeMin < m.codeMax)) {
        fail(Errc::BadAsset, in.block(), ": code range ", m.codeMin, " .. ", m.codeMax,
             " is not a finite MIN < MAX");
    }
    const std::uint8_t videoCodec = in.u8("codec");
    if (videoCodec != std::uint8_t(codec::VideoCodec::Vp9) &&
        videoCodec != std::uint8_t(codec::VideoCodec::Hevc)) {
        fail(Errc::BadAsset, in.block(), ": codec has the unknown value ", int(videoCodec));
    }
    const std::uint8_t chroma = in.u8("chroma format");
    if (chroma != std::uint8_t(codec::ChromaFormat::Yuv420) &&
        chroma != std::uint8_t(codec::ChromaFormat::Yuv444)) {
        fail(Errc::BadAsset, in.block(), ": chroma format has the unknown value ", int(chroma));
    }
    if (chroma == std::uint8_t(codec::ChromaFormat::Yuv420) && (width % 2 != 0 || height % 2 != 0)) {
        fail(Errc::BadAsset, in.block(), ": map size ", width, " x ", height,
             " is odd, which 4:2:0 maps never are");
    }
    in.skip(2, "reserved");
    s.codec = codec::VideoCodec(videoCodec);
    s.scheme = codec::Scheme::SingleI;
    s.width = int(width);
    s.height = int(height);
    s.chroma = codec::ChromaFormat(chroma);
    s.bitDepth = 8;
    s.matrix = codec::YuvMatrix::Bt709;
    s.range = codec::YuvRange::Full;
    s.referenceView = in.u32("reference cell");
    if (s.referenceView >= cells) {
        fail(Errc::BadAsset, in.block(), ": reference cell ", s.referenceView, " is outside the ", cells,
             " cells");
    }
    const std::uint32_t packets = in.u32("packet count");
    const std::uint32_t expected =
        partCells ? std::uint32_t(partCells->size()) + 1 -
                        std::uint32_t(std::count(partCells->begin(), partCells->end(), s.referenceView))
                  : cells;
    if (packets != expected) {
        fail(Errc::BadAsset, in.block(), ": ", packets, " packets, ",
             partCells ? "the part's cells and the reference need " : "the ",
             partCells ? "" : concat(cells, " cells need "), expected);
    }
    const std::uint32_t storedCrc = in.u32("table CRC");
    const auto codecPrivate = in.blob("codec private data", kMaxBlobSize);
    s.codecPrivate.assign(codecPrivate.begin(), codecPrivate.end());
    const std::size_t tableEnd = in.position() + std::size_t(packets) * kCodedMapEntrySize;
    if (tableEnd > bytes.size()) {
        fail(Errc::BadAsset, in.block(), " is truncated: its table of ", packets, " packets ends at ",
             tableEnd, ", the section has ", sectionSize, " bytes");
    }
    if (!checksumMatchesWithFieldZeroed(bytes.first(tableEnd), kTableCrcOffset, storedCrc)) {
        fail(Errc::BadAsset, in.block(), ": table checksum mismatch (the coded focus-map table is corrupt)");
    }
    std::vector<bool> wanted(cells, partCells == nullptr);
    if (partCells) {
        for (const std::uint32_t cell : *partCells) {
            if (cell >= cells) {
                fail(Errc::InvalidArgument, in.block(), ": the part's cell ", cell, " is outside the ", cells,
                     " cells"); // caller's error
            }
            wanted[cell] = true;
        }
    }
    wanted[s.referenceView] = true;
    t.packetOfCell.assign(cells, -1);
    for (std::uint32_t i = 0; i < packets; ++i) {
        const std::string block = concat(in.block(), ": entry ", i);
        CodedMapTable::Entry e;
        e.offset = in.u64("offset");
        e.size = in.u32("size");
        e.crc32 = in.u32("CRC");
        codec::EncodedPacket packet;
        packet.info.view = in.u32("cell");
        const std::uint8_t type = in.u8("frame type");
        in.skip(3, "reserved");
        if (e.size == 0 || e.size > kMaxPacketSize || e.offset < tableEnd || e.offset > sectionSize ||
            e.size > sectionSize - e.offset) {
            fail(Errc::BadAsset, block, ": packet (offset ", e.offset, ", ", e.size,
                 " bytes) lies outside the section of ", sectionSize, " bytes");
        }
        const bool first = i == 0;
        const FrameType expectedType = first ? FrameType::Intra : FrameType::Predicted;
        if (type != std::uint8_t(expectedType) || (first && packet.info.view != s.referenceView)) {
            fail(Errc::BadAsset, block, ": frame type ", int(type), " of cell ", packet.info.view,
                 ": the reference cell's intra frame comes first, then predicted frames");
        }
        // Predicted cells ascending: one layout for the same maps, so the same cook gives the same bytes.
        const bool ascending = first || i == 1 || packet.info.view > m.packets.back().info.view;
        if (packet.info.view >= cells || !wanted[packet.info.view] ||
            t.packetOfCell[packet.info.view] != -1 || !ascending) {
            fail(Errc::BadAsset, block, ": cell ", packet.info.view, " is outside the ", cells,
                 " cells, not one of this file's, out of ascending order, or has a second packet");
        }
        t.packetOfCell[packet.info.view] = std::int32_t(i);
        packet.info.type = expectedType;
        packet.info.dependsOn = first ? -1 : 0;
        packet.info.size = e.size;
        t.entries.push_back(e);
        m.packets.push_back(std::move(packet));
    }
    return t;
}

codec::YuvFrame quantiseFocusMap(const ImageF& map, const CodedFocusMaps& maps) {
    const codec::StreamDescription& s = maps.stream;
    if (map.width != s.width || map.height != s.height || map.channels != 1) {
        fail(Errc::InvalidArgument, "coded focus maps: a map is ", map.width, " x ", map.height, " x ",
             map.channels, ", the stream ", s.width, " x ", s.height, " x 1");
    }
    codec::YuvFrame frame;
    frame.width = s.width;
    frame.height = s.height;
    frame.chroma = s.chroma;
    frame.bitDepth = 8;
    const float scale = 255.0f / (maps.codeMax - maps.codeMin);
    frame.planes8[0].reserve(map.data.size());
    for (const float d : map.data) {
        const float code = std::isfinite(d) ? std::clamp((d - maps.codeMin) * scale, 0.0f, 255.0f) : 0.0f;
        frame.planes8[0].push_back(std::uint8_t(std::lround(code)));
    }
    // Chroma planes (YuvFrame::planeWidth's rule, spelled out: this module links the codec vocabulary only).
    const bool half = s.chroma == codec::ChromaFormat::Yuv420;
    const std::size_t chroma =
        std::size_t(half ? (s.width + 1) / 2 : s.width) * std::size_t(half ? (s.height + 1) / 2 : s.height);
    for (int plane = 1; plane < 3; ++plane) {
        frame.planes8[plane].assign(chroma, 128);
    }
    return frame;
}

ImageF dequantiseFocusMap(const codec::YuvFrame& frame, const CodedFocusMaps& maps, const std::string& what) {
    const codec::StreamDescription& s = maps.stream;
    if (frame.width != s.width || frame.height != s.height || frame.bitDepth != 8 ||
        frame.planes8[0].size() != std::size_t(s.width) * std::size_t(s.height)) {
        fail(Errc::BadAsset, what, ": decoded to ", frame.width, " x ", frame.height, " (", frame.bitDepth,
             "-bit), the section says ", s.width, " x ", s.height, " 8-bit");
    }
    ImageF map(s.width, s.height, 1);
    const float step = (maps.codeMax - maps.codeMin) / 255.0f;
    for (std::size_t i = 0; i < map.data.size(); ++i) {
        map.data[i] = maps.codeMin + step * float(frame.planes8[0][i]);
    }
    return map;
}

} // namespace lf::lfa
