#pragma once
// The views' own disparity in a cooked asset (docs/asset-format.md, "View-disparity section"): each view's
// map quantised over the grid's focus range widened by a margin and coded as a grey single-I stream of the
// views, like the cells' focus maps (CellMaps.hpp), so any view's map is one packet and shards code their own
// views. Decoding turns code 0 (at or beyond the far end of the code range) back into -d0, "no geometry".
#include "Asset/Lfa/LfaReader.hpp"
#include "Codec/CodecTypes.hpp"
#include "Core/Grid.hpp"
#include "Core/ViewDisparity.hpp"

#include <cstdint>
#include <span>

namespace lf::cook {

// How the maps are coded (chosen by measurement, docs/benchmarks.md "Cooked `.lfa` assets"): VP9 single-I,
// full range, 4:2:0 (4:4:4 for an odd map size), at this CRF and bit depth, at the view size / divisor.
inline constexpr int kViewDisparityCrf = 20;
inline constexpr int kViewDisparityBitDepth = 8;
struct ViewDisparityCoding {
    bool lossless = true;                  // lossless codes (LfaLosslessMaps.cpp); false: VP9 at `crf`
    int crf = kViewDisparityCrf;           // lossy only
    int bitDepth = kViewDisparityBitDepth; // 8 or 10 (12 lossless)
    int divisor = 1;                       // 1, 2, 4 or 8 (`lightfield cook --view-depth-scale`)
};
codec::EncodeSettings viewDisparityEncodeSettings(int width, int height, const ViewDisparityCoding& coding);

// The code range: the scan range widened by kViewDisparityMargin hypothesis steps (of 32) on each side, so a
// disparity beyond the scan range is coded at least that far from every hypothesis (clamped there), never
// as one of them. The no-geometry value -d0 lies below every range the node accepts (d + d0 > 0).
inline constexpr int kViewDisparityMargin = 2;
FocusRange viewDisparityCodeRange(const FocusRange& scan);

// The maps of `views` (view order) and of the reference view (the stream's intra frame, listed first),
// at the coding's divisor: `maps` must be at divisor 1 or at that divisor (point-sampled down otherwise).
// lf::Error naming the field when the maps do not fit the grid.
lfa::CodedMaps codeViewDisparity(const ViewDisparityMaps& maps, const GridMetadata& grid,
                                 const FocusRange& scan, std::uint32_t reference,
                                 std::span<const std::uint32_t> views,
                                 const ViewDisparityCoding& coding = {});

// Every view's map from an asset's section, decoded once (an asset holds every view's; lf::Error for a file
// without the section or a partial cook).
ViewDisparityMaps decodeViewDisparity(const lfa::Reader& reader);
// The same from a stream in memory holding every view's packet (the cook's own, to measure it).
ViewDisparityMaps decodeViewDisparity(const lfa::CodedMaps& coded, const GridMetadata& grid);

// The coded maps' error against the maps they were coded from, in hypothesis steps of the scan range
// ((max - min) / 32), over the samples whose disparity lies in the scan range; silhouettes are the samples
// whose 3 x 3 neighbourhood spans more than one step. `beyondInside`: samples beyond the code range's margin
// (background included) that decode inside the scan range (a consistency test could match them there).
struct DisparityError {
    double max = 0.0;
    double p99 = 0.0;
    double mean = 0.0;
    double silhouetteMax = 0.0;
    double silhouetteP99 = 0.0;
    std::uint64_t samples = 0;
    std::uint64_t silhouetteSamples = 0;
    std::uint64_t beyondInside = 0;
};
DisparityError disparityError(const ViewDisparityMaps& truth, const ViewDisparityMaps& coded,
                              const FocusRange& scan);

} // namespace lf::cook
