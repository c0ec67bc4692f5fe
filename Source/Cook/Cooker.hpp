#pragma once
// The cooking pipeline (DESIGN §4): a light field folder -> encoded views (Codec::encodeViews) ->
// optional focus maps (the CPU renderer at every grid cell's centre) -> an .lfa file, written
// atomically. Deterministic: the same folder and settings give the same bytes.
#include "Asset/Lfa/LfaFormat.hpp"
#include "Asset/LightFieldLoader.hpp"
#include "Cook/CookSettings.hpp"

#include <filesystem>
#include <functional>

namespace lf::cook {

// Called as each stage advances: stage is "loading", "encoding", "focus maps" or "writing".
using CookProgress = std::function<void(const char* stage, int done, int total)>;

// The contents of the .lfa for a loaded light field (views in the DESIGN order).
lfa::Contents cookContents(const LightField& lightField, const CookSettings& settings,
                           const CookProgress& progress = {});

// One focus map per grid cell: the novel view at (c + 0.5, r + 0.5) rendered with default focus
// settings (and `divisor` as the map resolution) by the CPU reference renderer.
lfa::FocusMaps computeFocusMaps(const LightField& lightField, int divisor,
                                const ProgressCallback& progress = {});

struct CookResult {
    std::uint64_t fileBytes = 0;
    std::uint64_t packetBytes = 0;
    std::uint64_t decodedBytes = 0; // every view as RGBA8, for the compression ratio
};

// Loads `input` (a light field folder, docs/datasets.md), cooks it and writes `output` atomically.
CookResult cookFolder(const std::filesystem::path& input, const std::filesystem::path& output,
                      const CookSettings& settings, LoadOptions load = {}, const CookProgress& progress = {});

// "lightfield <version>": the cooker version stored in every file.
std::string cookerVersion();

} // namespace lf::cook
