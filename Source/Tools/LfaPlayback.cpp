#include "Tools/LfaPlayback.hpp"

#include "Asset/Lfa/LfaReader.hpp"
#include "Codec/ViewCache.hpp"
#include "Codec/ViewDecoder.hpp"

#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

namespace lf::tools {

namespace {

std::vector<std::uint32_t> cellViews(const GridMetadata& grid, int column, int row) {
    const auto at = [&](int c, int r) {
        return std::uint32_t(r * grid.columns + c);
    };
    return {at(column, row), at(column + 1, row), at(column, row + 1), at(column + 1, row + 1)};
}

} // namespace

void printPlaybackSweep(const std::string& path, double cacheMiB, double frameMs) {
    const auto frameTime = std::chrono::duration<double, std::milli>(frameMs);
    const lfa::Reader reader = lfa::Reader::open(path);
    const GridMetadata& grid = reader.metadata().grid;
    const std::vector<codec::PacketInfo> packets = reader.packetInfos();
    codec::ViewDecoder decoder(reader.metadata().stream, packets, reader.fetcher());
    double decodeMs = 0.0;
    auto decode = [&](std::uint32_t view) {
        const auto start = std::chrono::steady_clock::now();
        codec::YuvFrame frame = decoder.decode(view);
        decodeMs +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return frame;
    };
    const auto budget = std::size_t(cacheMiB * 1024.0 * 1024.0);
    std::vector<std::pair<int, int>> cells; // serpentine: neighbouring cells share two views
    for (int row = 0; row + 1 < grid.rows; ++row) {
        for (int i = 0; i + 1 < grid.columns; ++i) {
            cells.emplace_back(row % 2 == 0 ? i : grid.columns - 2 - i, row);
        }
    }
    const auto start = std::chrono::steady_clock::now();
    codec::ViewCacheStats stats;
    {
        codec::ViewCache cache(decode, budget);
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (i + 1 < cells.size()) {
                const auto next = cellViews(grid, cells[i + 1].first, cells[i + 1].second);
                cache.prefetch(next);
            }
            for (std::uint32_t view : cellViews(grid, cells[i].first, cells[i].second)) {
                cache.request(view);
            }
            std::this_thread::sleep_for(frameTime); // the renderer's share of the frame
        }
        stats = cache.stats();
    }
    const double wallMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const codec::PlaybackMemory memory =
        codec::playbackMemory(reader.metadata().stream, std::uint32_t(grid.viewCount()), budget);
    const double mib = 1024.0 * 1024.0;
    std::printf("playback sweep: %zu cells, %.1f ms per cell rendering, %llu requests, %llu hits, %llu "
                "misses, %llu decodes (%llu ahead), "
                "%llu evictions\n",
                cells.size(), frameMs, (unsigned long long)(stats.hits + stats.misses),
                (unsigned long long)stats.hits, (unsigned long long)stats.misses,
                (unsigned long long)stats.decodes, (unsigned long long)stats.prefetched,
                (unsigned long long)stats.evictions);
    std::printf("decode       %.2f ms per view (%.1f ms in all), sweep %.1f ms wall\n",
                stats.decodes ? decodeMs / double(stats.decodes) : 0.0, decodeMs, wallMs);
    std::printf("cache        peak %.2f MiB of a %.2f MiB budget; reference + in flight + budget %.2f MiB "
                "against %.2f MiB with every view decoded\n",
                double(stats.peakBytes) / mib, double(memory.cacheBudget) / mib, double(memory.total()) / mib,
                double(memory.allDecodedBytes) / mib);
}

} // namespace lf::tools
