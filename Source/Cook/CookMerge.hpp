#pragma once
// Joining the partial cooks of a sharded cook into one .lfa (docs/asset-format.md, "Partial cooks"). The
// parts must agree — the same metadata (grid, camera, settings, cooker), the same reference packet and input
// hash, the same map stream — and together hold every shard of one split exactly once; otherwise the merge
// is refused with an lf::Error naming the part, and nothing is written.
#include "Asset/Lfa/LfaFormat.hpp"
#include "Asset/Lfa/LfaReader.hpp"
#include "Core/Progress.hpp"

#include <filesystem>
#include <span>
#include <vector>

namespace lf::cook {

// The asset's contents from the opened parts (any order); every packet's CRC is verified on the way.
lfa::Contents mergeParts(std::span<const lfa::Reader> parts, const ProgressCallback& progress = {});

struct MergeResult {
    std::uint64_t fileBytes = 0;
    int parts = 0;
    int views = 0;
    int cells = 0;
};

// Opens every part (lf::Error naming the file for a missing or corrupt one), merges, writes `output`
// atomically. Nothing is written unless every check passed.
MergeResult mergeFiles(std::span<const std::filesystem::path> parts, const std::filesystem::path& output,
                       const ProgressCallback& progress = {});

} // namespace lf::cook
