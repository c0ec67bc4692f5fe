// A partial cook's shard section (docs/asset-format.md, "Partial cooks"): shard K of N, its views with the
// hashes of their input pixels, its focus-map cells; one CRC over the section.
#include "Asset/Lfa/LfaBytes.hpp"
#include "Asset/Lfa/LfaCompression.hpp"
#include "Asset/Lfa/LfaSections.hpp"

#include <algorithm>

namespace lf::lfa {

namespace {

constexpr std::size_t kShardHeaderSize = 32;
constexpr std::size_t kShardCrcOffset = 24;
constexpr std::size_t kShardViewSize = 16;
constexpr std::uint32_t kMaxShardCount = 64u * 64u;

} // namespace

std::vector<std::uint8_t> encodeShardSection(const ShardInfo& shard) {
    ByteWriter out;
    out.u32(shard.index);
    out.u32(shard.count);
    out.u32(std::uint32_t(shard.views.size()));
    out.u32(std::uint32_t(shard.cells.size()));
    out.u64(shard.referenceHash);
    out.u32(0); // CRC, patched below
    out.u32(0); // reserved
    for (const ShardInfo::View& view : shard.views) {
        out.u32(view.view);
        out.u32(0); // reserved
        out.u64(view.hash);
    }
    for (const std::uint32_t cell : shard.cells) {
        out.u32(cell);
    }
    out.patchU32(kShardCrcOffset, crc32(out.bytes()));
    return std::move(out.bytes());
}

ShardInfo decodeShardSection(std::span<const std::uint8_t> bytes, const GridMetadata& grid,
                             std::uint32_t referenceView, const std::string& name) {
    ByteReader in(bytes, name + ": shard section");
    if (bytes.size() >= kShardHeaderSize) {
        ByteReader crcField(bytes.subspan(kShardCrcOffset, 4), in.block());
        if (!checksumMatchesWithFieldZeroed(bytes, kShardCrcOffset, crcField.u32("CRC"))) {
            fail(Errc::BadAsset, in.block(), ": checksum mismatch (the shard section is corrupt)");
        }
    }
    ShardInfo shard;
    shard.index = in.u32("shard index");
    shard.count = in.u32("shard count");
    if (shard.count < 1 || shard.count > kMaxShardCount || shard.index < 1 || shard.index > shard.count) {
        fail(Errc::BadAsset, in.block(), ": shard ", shard.index, " of ", shard.count,
             " is not 1 <= K <= N <= ", kMaxShardCount);
    }
    const std::uint32_t views = std::uint32_t(grid.viewCount());
    const std::uint32_t cells = std::uint32_t((grid.columns - 1) * (grid.rows - 1));
    const std::uint32_t viewCount = in.u32("view count");
    const std::uint32_t cellCount = in.u32("cell count");
    if (viewCount >= views || cellCount > cells) {
        fail(Errc::BadAsset, in.block(), ": ", viewCount, " views and ", cellCount, " cells do not fit the ",
             grid.columns, " x ", grid.rows, " grid (at most ", views - 1, " views besides the reference, ",
             cells, " cells)");
    }
    const std::size_t size = kShardHeaderSize + viewCount * kShardViewSize + cellCount * 4;
    if (bytes.size() != size) {
        fail(Errc::BadAsset, in.block(), " is ", bytes.size(), " bytes, its ", viewCount, " views and ",
             cellCount, " cells take ", size);
    }
    shard.referenceHash = in.u64("reference hash");
    in.skip(8, "CRC and reserved");
    for (std::uint32_t i = 0; i < viewCount; ++i) {
        ShardInfo::View view;
        view.view = in.u32("view");
        in.skip(4, "reserved");
        view.hash = in.u64("view hash");
        if (view.view >= views || view.view == referenceView ||
            (!shard.views.empty() && view.view <= shard.views.back().view)) {
            fail(Errc::BadAsset, in.block(), ": view ", view.view, " (entry ", i,
                 ") is not an ascending view of the grid's ", views, " other than the reference ",
                 referenceView);
        }
        shard.views.push_back(view);
    }
    for (std::uint32_t i = 0; i < cellCount; ++i) {
        const std::uint32_t cell = in.u32("cell");
        if (cell >= cells || (!shard.cells.empty() && cell <= shard.cells.back())) {
            fail(Errc::BadAsset, in.block(), ": cell ", cell, " (entry ", i,
                 ") is not an ascending cell of the grid's ", cells);
        }
        shard.cells.push_back(cell);
    }
    return shard;
}

} // namespace lf::lfa
