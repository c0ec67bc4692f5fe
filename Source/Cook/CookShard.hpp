#pragma once
// Splitting a single-I cook into shards (docs/asset-format.md, "Partial cooks"). Under single-I every P
// depends on the reference alone and each focus map on its cell's views alone, so the work splits into N
// parts that share nothing but the reference: shard K encodes the reference, its run of the other views and
// its run of the cells, and reads only the views those need. Which views and cells a shard holds is a
// function of the grid, the reference and N, so every machine computes the same split.
#include "Core/Grid.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

namespace lf::cook {

inline constexpr int kMaxShards = 4096; // one shard per view of the largest grid

// Shard `index` of `count`, both counted from 1 ("2/4" is the second of four).
struct Shard {
    int index = 1;
    int count = 1;
    bool operator==(const Shard&) const = default;
};

// "K/N" with 1 <= K <= N <= kMaxShards; lf::Error naming the text otherwise.
Shard parseShard(std::string_view text);

// What shard K of N holds: its part of the views other than the reference (in view order, split into N
// contiguous runs whose lengths differ by at most one) and, with focus maps, its part of the cells (cell
// index r * (columns - 1) + c, split the same way). A run may be empty when N exceeds the views or cells.
struct ShardWork {
    std::vector<std::uint32_t> views;
    std::vector<std::uint32_t> cells;
};
ShardWork shardWork(const GridMetadata& grid, std::uint32_t reference, bool focusMaps, Shard shard);

// Every view (view order) the shard reads: the reference, its views and, with focus maps, the four corners of
// its cells and of the reference cell (the map stream's intra frame, in every part) and, when the grid
// carries no focus range, the four views the automatic range is estimated from (CellMaps.hpp).
std::vector<bool> viewsRead(const GridMetadata& grid, std::uint32_t reference, bool focusMaps,
                            const ShardWork& work);

} // namespace lf::cook
