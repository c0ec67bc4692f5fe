#pragma once
// The cooking pipeline (DESIGN §4): a light field folder -> encoded views -> optional focus maps (the CPU
// renderer at every grid cell's centre, coded like the views) -> an .lfa file, written atomically.
// Deterministic: the same folder and settings give the same bytes, and so does a cook split into shards
// and merged (CookShard.hpp, CookMerge.hpp): a whole cook is shard 1 of 1 without its shard section.
#include "Asset/Lfa/LfaFormat.hpp"
#include "Asset/LightFieldLoader.hpp"
#include "Cook/CookSettings.hpp"
#include "Cook/CookShard.hpp"
#include "Cook/QualityChoice.hpp"
#include "Cook/ViewDisparityCoding.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

namespace lf::cook {

// Called as each stage advances: stage is "loading", "choosing quality" (candidates measured, with
// CookSettings::maxLossDb), "encoding", "focus maps" or "writing".
using CookProgress = std::function<void(const char* stage, int done, int total)>;

// Whether `settings` choose the quality by measurement on this grid (CookSettings::maxLossDb set, single-I,
// a grid with a sample to measure); otherwise the cook encodes at the fixed settings.
bool choosesQuality(const CookSettings& settings, const GridMetadata& grid);
// The views a cook of `settings` reads for choosing its quality (QualitySearch.hpp): every shard reads them.
std::vector<std::uint32_t> qualityViewsRead(const CookSettings& settings, const GridMetadata& grid);

// The quality a cook of `settings` encodes this light field with, as a record (QualityChoice.hpp): the
// quality search's choice on its sample (whose views must be loaded), or, where it does not choose, a record
// that the quality is fixed. What --choose-quality writes and --quality-from (CookSettings::qualityFrom)
// reads back.
QualityRecord chooseQualityRecord(const LightField& lightField, const CookSettings& settings,
                                  const CookProgress& progress = {});

// The contents of the .lfa for a loaded light field (views in the DESIGN order). `chosen`, when given, gets
// the settings the cook encoded with (after a quality search: its CRF, bit depth and sample loss).
// `disparity` (each view's own, at native size or the coding's divisor) is stored when given and
// settings.viewDisparity is set.
lfa::Contents cookContents(const LightField& lightField, const CookSettings& settings,
                           const CookProgress& progress = {}, CookSettings* chosen = nullptr,
                           const ViewDisparityMaps* disparity = nullptr);

// The contents of shard `shard`'s partial cook: the reference's packet, the shard's views and cells, and its
// shard section. Only the views viewsRead() and qualityViewsRead() list need be loaded. Single-I only
// (lf::Error otherwise).
// `disparity` need hold only the maps of the views the shard holds and of the reference.
lfa::Contents cookShardContents(const LightField& lightField, const CookSettings& settings, Shard shard,
                                const CookProgress& progress = {}, CookSettings* chosen = nullptr,
                                const ViewDisparityMaps* disparity = nullptr);

// The per-cell maps of every cell at 1 / `divisor` of the view size, as floats (what coded maps quantise).
lfa::FocusMaps computeFocusMaps(const LightField& lightField, int divisor,
                                const ProgressCallback& progress = {});

struct CookResult {
    std::uint64_t fileBytes = 0;
    std::uint64_t packetBytes = 0;                    // the views' packets
    std::uint64_t focusMapBytes = 0;                  // the coded focus-map section
    std::uint64_t viewDisparityBytes = 0;             // the view-disparity section's packets and private data
    std::optional<DisparityError> viewDisparityError; // a whole cook's coded maps against its source's
    std::uint64_t decodedBytes = 0; // every view (of the shard) as RGBA8, for the compression ratio
    int views = 0;                  // views encoded
    int cells = 0;                  // focus maps computed
    std::vector<std::filesystem::path> inputs; // every file read (a build's dependency file)
    CookSettings settings;                     // what it encoded with (the quality chosen, if it was)
};

// Loads `input` (a light field folder, docs/datasets.md), cooks it — whole, or only shard `shard` reading
// only the views that shard needs — and writes `output` atomically (an .lfa, or a partial cook).
CookResult cookFolder(const std::filesystem::path& input, const std::filesystem::path& output,
                      const CookSettings& settings, LoadOptions load = {}, const CookProgress& progress = {},
                      std::optional<Shard> shard = std::nullopt);

struct QualityChoiceResult {
    QualityRecord record;
    std::vector<std::filesystem::path> inputs; // every file read (a build's dependency file)
};

// `lightfield cook IN FILE --choose-quality`: loads from `input` only the views the quality search reads
// (none when the quality is fixed), makes the record and writes it to `output` atomically.
QualityChoiceResult chooseQualityFile(const std::filesystem::path& input, const std::filesystem::path& output,
                                      const CookSettings& settings, LoadOptions load = {},
                                      const CookProgress& progress = {});

// "lightfield <version>": the cooker version stored in every file.
std::string cookerVersion();

// FNV-1a 64 of a view's size (two u32, little-endian) and RGBA8 pixels, rows top to bottom: the input hash
// a partial cook records for each view it encoded.
std::uint64_t viewHash(const ImageRGBA8& view);

} // namespace lf::cook
