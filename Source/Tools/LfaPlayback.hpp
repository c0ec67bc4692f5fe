#pragma once
// `lightfield info FILE.lfa --playback`: a measured playback of the asset through the ViewCache, the way
// a player uses it (docs/asset-format.md, "Memory for playback"; figures in docs/benchmarks.md).
#include <string>

namespace lf::tools {

// A camera sweeps every grid cell in serpentine order; at each cell the four corner views are requested
// and the next cell's four are prefetched, then `frameMs` pass (the renderer's work, during which the
// worker decodes ahead). Prints decode times, hits and the cache's peak bytes.
void printPlaybackSweep(const std::string& path, double cacheMiB, double frameMs);

} // namespace lf::tools
