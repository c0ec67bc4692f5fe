// The optional .lfa focus-map section (docs/asset-format.md, "Focus maps"): one Deflate-compressed
// float32 map per grid cell, each with its own CRC-32, so a node can load the cells it needs.
#include "Asset/Lfa/LfaBytes.hpp"
#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaSections.hpp"

#include <algorithm>
#include <cmath>

namespace lf::lfa {

namespace {

// The table CRC covers the section header and the table, with the CRC field itself zero.
constexpr std::size_t kTableCrcOffset = 20;

int cellCount(const GridMetadata& grid) {
    return (grid.columns - 1) * (grid.rows - 1);
}

} // namespace

std::size_t focusMapTableSize(const GridMetadata& grid) {
    return kFocusMapHeaderSize + std::size_t(cellCount(grid)) * kFocusMapEntrySize;
}

std::vector<std::uint8_t> encodeFocusMaps(const FocusMaps& maps, const GridMetadata& grid) {
    if (int(maps.maps.size()) != cellCount(grid)) {
        fail(Errc::InvalidArgument, "focus maps: ", maps.maps.size(), " maps given, the ", grid.columns,
             " x ", grid.rows, " grid has ", cellCount(grid), " cells");
    }
    if (maps.width < 1 || maps.height < 1 || maps.width > grid.width || maps.height > grid.height) {
        fail(Errc::InvalidArgument, "focus maps: map size ", maps.width, " x ", maps.height,
             " must be within the view size ", grid.width, " x ", grid.height);
    }
    std::vector<std::vector<std::uint8_t>> compressed;
    for (const ImageF& map : maps.maps) {
        if (map.width != maps.width || map.height != maps.height || map.channels != 1) {
            fail(Errc::InvalidArgument, "focus maps: a map is ", map.width, " x ", map.height, " x ",
                 map.channels, ", expected ", maps.width, " x ", maps.height, " x 1");
        }
        ByteWriter samples;
        for (float value : map.data) {
            samples.f32(value);
        }
        compressed.push_back(deflate(samples.bytes()));
    }
    ByteWriter out;
    out.u32(std::uint32_t(grid.columns - 1));
    out.u32(std::uint32_t(grid.rows - 1));
    out.u32(std::uint32_t(maps.width));
    out.u32(std::uint32_t(maps.height));
    out.u8(std::uint8_t(SampleFormat::Float32));
    out.zeros(3);
    out.u32(0); // table CRC, patched below
    std::uint64_t offset = focusMapTableSize(grid);
    for (const auto& bytes : compressed) {
        out.u64(offset);
        out.u32(std::uint32_t(bytes.size()));
        out.u32(crc32(bytes));
        offset += bytes.size();
    }
    out.patchU32(kTableCrcOffset, crc32(out.bytes()));
    for (const auto& bytes : compressed) {
        out.append(bytes);
    }
    return std::move(out.bytes());
}

FocusMapTable decodeFocusMapTable(std::span<const std::uint8_t> table, std::uint64_t sectionSize,
                                  const GridMetadata& grid, const std::string& name) {
    ByteReader in(table, name + ": focus-map section");
    if (table.size() >= kFocusMapHeaderSize) {
        ByteReader crcField(table.subspan(kTableCrcOffset, 4), in.block());
        if (!checksumMatchesWithFieldZeroed(table, kTableCrcOffset, crcField.u32("table CRC"))) {
            fail(Errc::BadAsset, in.block(), ": table checksum mismatch (the focus-map table is corrupt)");
        }
    }
    FocusMapTable t;
    t.cellColumns = int(in.u32("cell columns"));
    t.cellRows = int(in.u32("cell rows"));
    if (t.cellColumns != grid.columns - 1 || t.cellRows != grid.rows - 1) {
        fail(Errc::BadAsset, in.block(), ": ", t.cellColumns, " x ", t.cellRows, " cells do not match the ",
             grid.columns, " x ", grid.rows, " grid");
    }
    const std::uint32_t width = in.u32("map width");
    const std::uint32_t height = in.u32("map height");
    if (width < 1 || height < 1 || width > std::uint32_t(grid.width) || height > std::uint32_t(grid.height)) {
        fail(Errc::BadAsset, in.block(), ": map size ", width, " x ", height,
             " must be within the view size ", grid.width, " x ", grid.height);
    }
    t.width = int(width);
    t.height = int(height);
    const std::uint8_t format = in.u8("sample format");
    if (format != std::uint8_t(SampleFormat::Float32)) {
        fail(Errc::BadAsset, in.block(), ": sample format ", int(format), " is unknown (2 = float32)");
    }
    in.skip(3, "reserved");
    in.skip(4, "table CRC");
    const std::uint64_t tableEnd = focusMapTableSize(grid);
    for (int i = 0; i < cellCount(grid); ++i) {
        FocusMapTable::Entry e;
        e.offset = in.u64("map offset");
        e.size = in.u32("map size");
        e.crc32 = in.u32("map CRC");
        if (e.offset < tableEnd || e.offset > sectionSize || e.size > sectionSize - e.offset || e.size == 0) {
            fail(Errc::BadAsset, in.block(), ": map of cell ", i, " (offset ", e.offset, ", ", e.size,
                 " bytes) lies outside the section of ", sectionSize, " bytes");
        }
        t.entries.push_back(e);
    }
    return t;
}

ImageF decodeFocusMap(std::span<const std::uint8_t> compressed, const FocusMapTable& table,
                      const std::string& what) {
    const std::size_t samples = std::size_t(table.width) * std::size_t(table.height);
    const std::vector<std::uint8_t> raw = inflate(compressed, samples * 4, what);
    ImageF map(table.width, table.height, 1);
    ByteReader in(raw, what);
    for (float& value : map.data) {
        value = in.f32("sample");
        if (!std::isfinite(value)) {
            fail(Errc::BadAsset, what, ": holds a sample that is not a finite number");
        }
    }
    return map;
}

} // namespace lf::lfa
