// The coded-map sections (docs/asset-format.md, "Coded focus-map section", "View-disparity section"): maps as
// codes in a grey single-I video stream, each packet with its own CRC, so a node loads the maps it needs. The
// cells' focus maps (1.1) and the views' own disparity (1.2) share this layout and this code.
#include "Asset/Lfa/LfaBytes.hpp"
#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaSections.hpp"

#include <algorithm>
#include <cmath>

namespace lf::lfa {

namespace {

constexpr std::size_t kTableCrcOffset = 36;

// What one section's maps are of: the grid's cells (focus maps) or its views (view disparity).
struct Items {
    const char* section; // in messages: "<file>: <section>: ..."
    const char* noun;    // "cell" or "view"
    std::uint32_t columns;
    std::uint32_t rows;
    std::uint32_t count() const { return columns * rows; }
};

Items itemsOf(CodedMapSection section, const GridMetadata& grid) {
    if (section == CodedMapSection::ViewDisparity) {
        return {"view-disparity section", "view", std::uint32_t(grid.columns), std::uint32_t(grid.rows)};
    }
    return {"coded focus-map section", "cell", std::uint32_t(grid.columns - 1), std::uint32_t(grid.rows - 1)};
}

int ceilDiv(int a, int b) {
    return (a + b - 1) / b;
}

// View disparity: the map is the view size / divisor, rounded up.
bool viewDisparitySize(const GridMetadata& grid, int divisor, std::uint32_t width, std::uint32_t height) {
    return width == std::uint32_t(ceilDiv(grid.width, divisor)) &&
           height == std::uint32_t(ceilDiv(grid.height, divisor));
}

int maxCode(int bitDepth) {
    return (1 << bitDepth) - 1;
}

// Focus maps: 8-bit video; view disparity: 8- or 10-bit video, or lossless 8-, 10- or 12-bit codes.
bool bitDepthAllowed(CodedMapSection section, bool lossless, int bitDepth) {
    if (section == CodedMapSection::FocusMaps) {
        return bitDepth == 8;
    }
    return bitDepth == 8 || bitDepth == 10 || (lossless && bitDepth == 12);
}

const char* bitDepthsText(CodedMapSection section, bool lossless) {
    return section == CodedMapSection::FocusMaps ? "8" : lossless ? "8, 10 or 12" : "8 or 10";
}

} // namespace

std::vector<std::uint8_t> encodeCodedMaps(const CodedMaps& maps, const GridMetadata& grid,
                                          CodedMapSection section) {
    const codec::StreamDescription& s = maps.stream;
    const Items items = itemsOf(section, grid);
    const bool views = section == CodedMapSection::ViewDisparity;
    const char* what = views ? "view disparity" : "coded focus maps";
    if (s.width < 1 || s.height < 1 || s.width > grid.width || s.height > grid.height) {
        fail(Errc::InvalidArgument, what, ": map size ", s.width, " x ", s.height,
             " must be within the view size ", grid.width, " x ", grid.height);
    }
    if (views && (maps.divisor < 1 || maps.divisor > kMaxViewDisparityDivisor ||
                  !viewDisparitySize(grid, maps.divisor, std::uint32_t(s.width), std::uint32_t(s.height)))) {
        fail(Errc::InvalidArgument, what, ": map size ", s.width, " x ", s.height, " is not the view size ",
             grid.width, " x ", grid.height, " / divisor ", maps.divisor, " (1..", kMaxViewDisparityDivisor,
             ")");
    }
    if (!bitDepthAllowed(section, maps.lossless, s.bitDepth)) {
        fail(Errc::InvalidArgument, what, ": ", s.bitDepth, "-bit codes (",
             bitDepthsText(section, maps.lossless), " are stored)");
    }
    if (maps.lossless && !views) {
        fail(Errc::InvalidArgument, what, ": lossless maps are for view disparity only");
    }
    if (!std::isfinite(maps.codeMin) || !std::isfinite(maps.codeMax) || !(maps.codeMin < maps.codeMax)) {
        fail(Errc::InvalidArgument, what, ": code range ", maps.codeMin, " .. ", maps.codeMax,
             " is not a finite MIN < MAX");
    }
    if (maps.packets.empty() || maps.packets.front().info.type != codec::FrameType::Intra ||
        maps.packets.front().info.view != s.referenceView) {
        fail(Errc::InvalidArgument, what, ": the first packet must be the reference ", items.noun,
             "'s intra frame");
    }
    if (maps.lossless && !s.codecPrivate.empty()) {
        fail(Errc::InvalidArgument, what, ": lossless maps have no codec private data");
    }
    ByteWriter out;
    out.u32(items.columns);
    out.u32(items.rows);
    out.u32(std::uint32_t(s.width));
    out.u32(std::uint32_t(s.height));
    out.f32(maps.codeMin);
    out.f32(maps.codeMax);
    out.u8(maps.lossless ? kLosslessMapCodec : std::uint8_t(s.codec));
    out.u8(maps.lossless ? 0 : std::uint8_t(s.chroma));
    if (views) {
        out.u8(std::uint8_t(s.bitDepth));
        out.u8(std::uint8_t(maps.divisor));
    } else {
        out.zeros(2); // reserved
    }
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
        out.u8(std::uint8_t(maps.lossless ? codec::FrameType::Intra : packet.info.type));
        out.zeros(3);
        offset += packet.bytes.size();
    }
    out.patchU32(kTableCrcOffset, crc32(out.bytes()));
    for (const codec::EncodedPacket& packet : maps.packets) {
        out.append(packet.bytes);
    }
    return std::move(out.bytes());
}

std::size_t codedMapTableBound(const GridMetadata& grid, CodedMapSection section) {
    return kCodedMapHeaderSize + 4 + kMaxBlobSize +
           std::size_t(itemsOf(section, grid).count()) * kCodedMapEntrySize;
}

CodedMapTable decodeCodedMaps(std::span<const std::uint8_t> bytes, std::uint64_t sectionSize,
                              const GridMetadata& grid, const std::vector<std::uint32_t>* partItems,
                              const std::string& name, CodedMapSection section) {
    using codec::FrameType;
    const Items items = itemsOf(section, grid);
    const bool views = section == CodedMapSection::ViewDisparity;
    ByteReader in(bytes, concat(name, ": ", items.section));
    CodedMapTable t;
    CodedMaps& m = t.maps;
    codec::StreamDescription& s = m.stream;
    const std::uint32_t count = items.count();
    const std::uint32_t columns = in.u32(views ? "view columns" : "cell columns");
    const std::uint32_t rows = in.u32(views ? "view rows" : "cell rows");
    if (columns != items.columns || rows != items.rows) {
        fail(Errc::BadAsset, in.block(), ": ", columns, " x ", rows, " ", items.noun, "s do not match the ",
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
    m.lossless = views && videoCodec == kLosslessMapCodec;
    if (videoCodec != std::uint8_t(codec::VideoCodec::Vp9) &&
        videoCodec != std::uint8_t(codec::VideoCodec::Hevc) && !m.lossless) {
        fail(Errc::BadAsset, in.block(), ": codec has the unknown value ", int(videoCodec));
    }
    const std::uint8_t chroma = in.u8("chroma format");
    if (m.lossless ? chroma != 0
                   : chroma != std::uint8_t(codec::ChromaFormat::Yuv420) &&
                         chroma != std::uint8_t(codec::ChromaFormat::Yuv444)) {
        fail(Errc::BadAsset, in.block(), ": chroma format has the ", m.lossless ? "" : "unknown ", "value ",
             int(chroma), m.lossless ? " (lossless maps have none: 0)" : "");
    }
    if (chroma == std::uint8_t(codec::ChromaFormat::Yuv420) && (width % 2 != 0 || height % 2 != 0)) {
        fail(Errc::BadAsset, in.block(), ": map size ", width, " x ", height,
             " is odd, which 4:2:0 maps never are");
    }
    s.bitDepth = 8;
    m.divisor = 1;
    if (views) {
        s.bitDepth = in.u8("bit depth");
        if (!bitDepthAllowed(section, m.lossless, s.bitDepth)) {
            fail(Errc::BadAsset, in.block(), ": bit depth ", s.bitDepth, " is not ",
                 bitDepthsText(section, m.lossless));
        }
        m.divisor = in.u8("divisor");
        if (m.divisor < 1 || m.divisor > kMaxViewDisparityDivisor ||
            !viewDisparitySize(grid, m.divisor, width, height)) {
            fail(Errc::BadAsset, in.block(), ": map size ", width, " x ", height, " is not the view size ",
                 grid.width, " x ", grid.height, " / divisor ", m.divisor, " (1..", kMaxViewDisparityDivisor,
                 ", rounded up)");
        }
    } else {
        in.skip(2, "reserved");
    }
    s.codec = m.lossless ? codec::VideoCodec::Vp9 : codec::VideoCodec(videoCodec); // unused when lossless
    s.scheme = codec::Scheme::SingleI;
    s.width = int(width);
    s.height = int(height);
    s.chroma = m.lossless ? codec::ChromaFormat::Yuv444 : codec::ChromaFormat(chroma); // unused when lossless
    s.matrix = codec::YuvMatrix::Bt709;
    s.range = codec::YuvRange::Full;
    s.referenceView = in.u32(views ? "reference view" : "reference cell");
    if (s.referenceView >= count) {
        fail(Errc::BadAsset, in.block(), ": reference ", items.noun, " ", s.referenceView, " is outside the ",
             count, " ", items.noun, "s");
    }
    const std::uint32_t packets = in.u32("packet count");
    const std::uint32_t expected =
        partItems ? std::uint32_t(partItems->size()) + 1 -
                        std::uint32_t(std::count(partItems->begin(), partItems->end(), s.referenceView))
                  : count;
    if (packets != expected) {
        fail(Errc::BadAsset, in.block(), ": ", packets, " packets, ",
             partItems ? concat("the part's ", items.noun, "s and the reference need ")
                       : concat("the ", count, " ", items.noun, "s need "),
             expected);
    }
    const std::uint32_t storedCrc = in.u32("table CRC");
    const auto codecPrivate = in.blob("codec private data", kMaxBlobSize);
    s.codecPrivate.assign(codecPrivate.begin(), codecPrivate.end());
    if (m.lossless && !s.codecPrivate.empty()) {
        fail(Errc::BadAsset, in.block(), ": ", s.codecPrivate.size(),
             " bytes of codec private data, lossless maps have none");
    }
    const std::size_t tableEnd = in.position() + std::size_t(packets) * kCodedMapEntrySize;
    if (tableEnd > bytes.size()) {
        fail(Errc::BadAsset, in.block(), " is truncated: its table of ", packets, " packets ends at ",
             tableEnd, ", the section has ", sectionSize, " bytes");
    }
    if (!checksumMatchesWithFieldZeroed(bytes.first(tableEnd), kTableCrcOffset, storedCrc)) {
        fail(Errc::BadAsset, in.block(), ": table checksum mismatch (the ",
             views ? "view-disparity" : "coded focus-map", " table is corrupt)");
    }
    std::vector<bool> wanted(count, partItems == nullptr);
    if (partItems) {
        for (const std::uint32_t item : *partItems) {
            if (item >= count) {
                fail(Errc::InvalidArgument, in.block(), ": the part's ", items.noun, " ", item,
                     " is outside the ", count, " ", items.noun, "s"); // caller's error
            }
            wanted[item] = true;
        }
    }
    wanted[s.referenceView] = true;
    t.packetOfItem.assign(count, -1);
    for (std::uint32_t i = 0; i < packets; ++i) {
        const std::string block = concat(in.block(), ": entry ", i);
        CodedMapTable::Entry e;
        e.offset = in.u64("offset");
        e.size = in.u32("size");
        e.crc32 = in.u32("CRC");
        codec::EncodedPacket packet;
        packet.info.view = in.u32(items.noun);
        const std::uint8_t type = in.u8("frame type");
        in.skip(3, "reserved");
        if (e.size == 0 || e.size > kMaxPacketSize || e.offset < tableEnd || e.offset > sectionSize ||
            e.size > sectionSize - e.offset) {
            fail(Errc::BadAsset, block, ": packet (offset ", e.offset, ", ", e.size,
                 " bytes) lies outside the section of ", sectionSize, " bytes");
        }
        const bool first = i == 0;
        // Lossless maps are all intra (each stands alone); the reference's still comes first.
        const FrameType expectedType = first || m.lossless ? FrameType::Intra : FrameType::Predicted;
        if (type != std::uint8_t(expectedType) || (first && packet.info.view != s.referenceView)) {
            fail(Errc::BadAsset, block, ": frame type ", int(type), " of ", items.noun, " ", packet.info.view,
                 ": the reference ", items.noun, "'s intra frame comes first, then ",
                 m.lossless ? "intra" : "predicted", " frames");
        }
        // Predicted maps ascending: one layout for the same maps, so the same cook gives the same bytes.
        const bool ascending = first || i == 1 || packet.info.view > m.packets.back().info.view;
        if (packet.info.view >= count || !wanted[packet.info.view] ||
            t.packetOfItem[packet.info.view] != -1 || !ascending) {
            fail(Errc::BadAsset, block, ": ", items.noun, " ", packet.info.view, " is outside the ", count,
                 " ", items.noun,
                 "s, not one of this file's, out of ascending order, or has a second packet");
        }
        t.packetOfItem[packet.info.view] = std::int32_t(i);
        packet.info.type = expectedType;
        packet.info.dependsOn = first || m.lossless ? -1 : 0;
        packet.info.size = e.size;
        t.entries.push_back(e);
        m.packets.push_back(std::move(packet));
    }
    return t;
}

std::vector<std::uint16_t> mapCodes(const ImageF& map, const CodedMaps& maps) {
    const codec::StreamDescription& s = maps.stream;
    if (map.width != s.width || map.height != s.height || map.channels != 1) {
        fail(Errc::InvalidArgument, "coded maps: a map is ", map.width, " x ", map.height, " x ",
             map.channels, ", the stream ", s.width, " x ", s.height, " x 1");
    }
    const int top = maxCode(s.bitDepth);
    const float scale = float(top) / (maps.codeMax - maps.codeMin);
    std::vector<std::uint16_t> codes;
    codes.reserve(map.data.size());
    for (const float d : map.data) {
        const float code = std::isfinite(d) ? std::clamp((d - maps.codeMin) * scale, 0.0f, float(top)) : 0.0f;
        codes.push_back(std::uint16_t(std::lround(code)));
    }
    return codes;
}

ImageF mapValues(std::span<const std::uint16_t> codes, const CodedMaps& maps) {
    ImageF map(maps.stream.width, maps.stream.height, 1);
    const float step = (maps.codeMax - maps.codeMin) / float(maxCode(maps.stream.bitDepth));
    for (std::size_t i = 0; i < map.data.size() && i < codes.size(); ++i) {
        map.data[i] = maps.codeMin + step * float(codes[i]);
    }
    return map;
}

codec::YuvFrame quantiseMap(const ImageF& map, const CodedMaps& maps) {
    const codec::StreamDescription& s = maps.stream;
    std::vector<std::uint16_t> codes = mapCodes(map, maps);
    codec::YuvFrame frame;
    frame.width = s.width;
    frame.height = s.height;
    frame.chroma = s.chroma;
    frame.bitDepth = s.bitDepth;
    // Chroma planes (YuvFrame::planeWidth's rule, spelled out: this module links the codec vocabulary only).
    const bool half = s.chroma == codec::ChromaFormat::Yuv420;
    const std::size_t chroma =
        std::size_t(half ? (s.width + 1) / 2 : s.width) * std::size_t(half ? (s.height + 1) / 2 : s.height);
    const auto mid = std::uint16_t(1 << (s.bitDepth - 1));
    if (s.bitDepth > 8) {
        frame.planes16[0] = std::move(codes);
        frame.planes16[1].assign(chroma, mid);
        frame.planes16[2].assign(chroma, mid);
    } else {
        frame.planes8[0].assign(codes.begin(), codes.end());
        frame.planes8[1].assign(chroma, std::uint8_t(mid));
        frame.planes8[2].assign(chroma, std::uint8_t(mid));
    }
    return frame;
}

ImageF dequantiseMap(const codec::YuvFrame& frame, const CodedMaps& maps, const std::string& what) {
    const codec::StreamDescription& s = maps.stream;
    const bool wide = s.bitDepth > 8;
    const std::size_t luma = wide ? frame.planes16[0].size() : frame.planes8[0].size();
    if (frame.width != s.width || frame.height != s.height || frame.bitDepth != s.bitDepth ||
        luma != std::size_t(s.width) * std::size_t(s.height)) {
        fail(Errc::BadAsset, what, ": decoded to ", frame.width, " x ", frame.height, " (", frame.bitDepth,
             "-bit), the section says ", s.width, " x ", s.height, " ", s.bitDepth, "-bit");
    }
    if (wide) {
        return mapValues(frame.planes16[0], maps);
    }
    const std::vector<std::uint16_t> codes(frame.planes8[0].begin(), frame.planes8[0].end());
    return mapValues(codes, maps);
}

} // namespace lf::lfa
