#pragma once
// lightfield bench maps: what the cooker's stored focus maps cost and what they change (docs/benchmarks.md
// "Focus maps"). For a dataset: the whole grid cooked with --focus-maps at the given resolution (the views'
// packet bytes against the maps' bytes), and the stride-k protocol in precomputed mode — each target
// synthesised from its four (uncompressed) input views with its cell's map, once with the float map the
// renderer computes at full resolution and once with the map as the cook stored it — so the PSNR
// difference is the maps' storage alone.
#include "Asset/LightFieldLoader.hpp"

#include <string>
#include <vector>

namespace lf::tools {

struct MapBenchRow {
    std::string dataset;
    int divisor = 4;
    int cells = 0;                     // of the whole grid
    int mapWidth = 0, mapHeight = 0;   // at `divisor`
    std::uint64_t viewPacketBytes = 0; // the whole grid's views, at the cook's default quality
    std::uint64_t mapBytes = 0;        // the coded focus-map section's packets and private data
    std::uint64_t float32Bytes = 0;    // the same maps in the 1.0 float32 section (Deflate)
    int targets = 0;
    double psnrFloatMaps = 0.0;  // mean over the stride-k targets, float maps at full resolution
    double psnrStoredMaps = 0.0; // the same targets, the stored maps
    double seconds = 0.0;
};

MapBenchRow benchFocusMaps(const std::string& dataset, const LoadOptions& load, int stride, int divisor);

std::string mapBenchTable(const std::vector<MapBenchRow>& rows);
std::string mapBenchJson(const std::vector<MapBenchRow>& rows);

} // namespace lf::tools
