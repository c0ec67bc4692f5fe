#include "Cook/CookShard.hpp"

#include "Cook/CellMaps.hpp"
#include "Core/Error.hpp"

#include <charconv>

namespace lf::cook {

namespace {

// Items [count * (k - 1) / n, count * k / n) of `count`: N runs whose lengths differ by at most one.
std::pair<std::size_t, std::size_t> run(std::size_t count, Shard shard) {
    const auto k = std::size_t(shard.index);
    const auto n = std::size_t(shard.count);
    return {count * (k - 1) / n, count * k / n};
}

int parseCount(std::string_view text, std::string_view whole) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
        fail(Errc::InvalidArgument, "shard '", whole, "' is not K/N (two whole numbers, e.g. 2/4)");
    }
    return value;
}

} // namespace

Shard parseShard(std::string_view text) {
    const std::size_t slash = text.find('/');
    if (slash == std::string_view::npos) {
        fail(Errc::InvalidArgument, "shard '", text, "' is not K/N (two whole numbers, e.g. 2/4)");
    }
    const Shard shard{parseCount(text.substr(0, slash), text), parseCount(text.substr(slash + 1), text)};
    if (shard.count < 1 || shard.count > kMaxShards || shard.index < 1 || shard.index > shard.count) {
        fail(Errc::InvalidArgument, "shard ", text, " needs 1 <= K <= N <= ", kMaxShards);
    }
    return shard;
}

ShardWork shardWork(const GridMetadata& grid, std::uint32_t reference, bool focusMaps, Shard shard) {
    if (shard.count < 1 || shard.count > kMaxShards || shard.index < 1 || shard.index > shard.count) {
        fail(Errc::InvalidArgument, "shard ", shard.index, "/", shard.count,
             " needs 1 <= K <= N <= ", kMaxShards);
    }
    const auto views = std::size_t(grid.viewCount());
    if (reference >= views) {
        fail(Errc::InvalidArgument, "reference view ", reference, " is outside the ", views, " views");
    }
    ShardWork work;
    const auto [first, last] = run(views - 1, shard); // positions among the views other than the reference
    for (std::size_t i = first; i < last; ++i) {
        work.views.push_back(std::uint32_t(i < reference ? i : i + 1));
    }
    if (focusMaps) {
        const auto [firstCell, lastCell] =
            run(std::size_t(grid.columns - 1) * std::size_t(grid.rows - 1), shard);
        for (std::size_t cell = firstCell; cell < lastCell; ++cell) {
            work.cells.push_back(std::uint32_t(cell));
        }
    }
    return work;
}

std::vector<bool> viewsRead(const GridMetadata& grid, std::uint32_t reference, bool focusMaps,
                            const ShardWork& work) {
    std::vector<bool> read(std::size_t(grid.viewCount()), false);
    read.at(reference) = true;
    for (const std::uint32_t view : work.views) {
        read.at(view) = true;
    }
    if (!focusMaps) {
        return read;
    }
    std::vector<std::uint32_t> cells = work.cells;
    cells.push_back(referenceCell(grid, reference));
    for (const std::uint32_t cell : cells) {
        for (const std::uint32_t view : cellCorners(grid, cell)) {
            read[view] = true;
        }
    }
    if (!grid.focusRange) {
        for (const std::uint32_t view : automaticRangeViews(grid)) {
            read[view] = true;
        }
    }
    return read;
}

} // namespace lf::cook
