#pragma once
// A quality chosen once for a sharded cook (docs/asset-format.md, "Choosing the quality once"). Every shard
// of a `--quality auto` cook would otherwise run the same search on the same sample (QualitySearch.hpp): on a
// small shard nearly all of its time. `lightfield cook IN FILE --choose-quality` runs the search alone and
// writes its choice to FILE; `--quality-from FILE` encodes with that choice instead of searching, so the
// shards' partials, and their merge, are the bytes of an unsharded auto cook.
//
// The file also says what the choice was made for: the cooker version, the settings the search depends on,
// the grid, and a hash of every sample view the search read. A cook refuses a file made for other settings
// or other views (a stale choice), naming the file and what differs, rather than encode with it.
//
// Text, one "key value" line each, in this order:
//   lightfield-quality-choice 1
//   cooker lightfield 0.9.0
//   request quality=auto max-loss=0.5 bit-depth=chosen codec=vp9 scheme=single-i chroma=444 ...
//   grid 16x16 view=32x32 spacing=0.1,0.1 fov=0.7 d0=0 focus=auto reference=8,8
//   sample 6,6 0123456789abcdef          (one per sample view: grid position, viewHash, hex)
//   chosen crf=18 bit-depth=10 loss=0.44123 met=yes
//   candidate crf=32 bit-depth=8 sample-bytes=1234 loss=0.61 decoded-psnr=40.21   (what was measured)
// A cook whose quality is fixed (--crf, or a grid or scheme the search cannot measure) gets a file without
// sample, chosen or candidate lines: it records only that there is nothing to choose.
#include "Cook/CookSettings.hpp"
#include "Cook/QualitySearch.hpp"
#include "Core/Grid.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lf::cook {

struct SampleViewHash {
    std::uint32_t column = 0, row = 0; // grid position
    std::uint64_t hash = 0;            // viewHash (Cooker.hpp) of the view as loaded
};

struct ChosenQuality {
    int crf = 0;
    int bitDepth = 8;
    double lossDb = 0.0; // the sample's measured loss, exactly (it goes into the cooker parameters)
    bool met = false;    // within the target; false: the lowest loss measured
};

struct QualityRecord {
    std::string source;                  // where it was read from, for messages (not stored)
    std::string cooker;                  // cookerVersion()
    std::string request;                 // qualityRequestText()
    std::string grid;                    // qualityGridText()
    std::vector<SampleViewHash> sample;  // empty for a fixed quality
    std::optional<ChosenQuality> chosen; // unset: the cook's quality is fixed
    std::vector<QualityCandidate> tried; // in the order measured
};

// What a quality search depends on in the settings: the target (or the fixed CRF and bit depth), the bit
// depths it may choose, codec, scheme, chroma, matrix and range. Not the focus maps, which it does not read.
std::string qualityRequestText(const CookSettings& settings);
// What it depends on in the grid: sizes, camera, focus range (or "auto") and the reference's position.
std::string qualityGridText(const GridMetadata& grid, std::uint32_t reference);

std::string formatQualityRecord(const QualityRecord& record);
// lf::Error (bad asset) naming `source` and the line for a file that is not a well-formed record.
QualityRecord parseQualityRecord(std::string_view text, const std::string& source);
// Reads and parses `path`; lf::Error naming it when it is missing or unreadable.
QualityRecord readQualityRecord(const std::filesystem::path& path);

// Throws lf::Error naming `given.source` and the first difference (cooker, settings, grid, a sample view)
// unless `given` was made for what `expected` describes (a record without chosen/tried: this cook's side).
void requireQualityRecordFits(const QualityRecord& given, const QualityRecord& expected);

} // namespace lf::cook
