#pragma once
// What a cook does besides reading the light field: the codec settings and the optional focus maps.
// `parametersText` is the one text form of the settings: stored in the .lfa metadata ("cooker
// parameters") and compared by the build-time cook to decide whether to re-cook.
#include "Codec/CodecTypes.hpp"
#include "Cook/ViewDisparityCoding.hpp"

#include <memory>
#include <optional>
#include <string>

namespace lf::cook {

struct QualityRecord; // QualityChoice.hpp

// The cook's codec settings unless told otherwise (with --quality auto, the default, the CRF and bit depth
// are then chosen by measurement; these are --quality fixed's): the codec's defaults (VP9, single-I, its
// default CRF) with 4:4:4 chroma, which the measurement chose over 4:2:0 (docs/benchmarks.md "Cook quality":
// on lego and the bundled captures 4:4:4 at CRF 26 renders better than 4:2:0 at CRF 14 in about half the
// bytes).
codec::EncodeSettings defaultCookEncoding();

// The default target of the quality search: issue 15 item 4's goal.
inline constexpr double kDefaultMaxLossDb = 0.5;

struct CookSettings {
    codec::EncodeSettings encode = defaultCookEncoding();
    // Quality chosen by measurement (Cook/QualitySearch.hpp, the default): the CRF and bit depth of the
    // fewest bytes whose sample of rendered novel views loses at most this many dB against the uncooked
    // views. Unset: encode.crf and encode.bitDepth as given. Applies to single-I on a grid of at least 3 x 3
    // views; other cooks use the fixed settings.
    std::optional<double> maxLossDb = kDefaultMaxLossDb;
    bool chooseBitDepth = true; // with maxLossDb: 8 or 10 bits chosen too; false: encode.bitDepth kept
    // What the cook measured for the settings it chose (set by the cook, part of the parameters text).
    std::optional<double> sampleLossDb;
    // A quality chosen before (--quality-from, QualityChoice.hpp): used instead of searching, once the cook
    // has checked it was chosen for these settings and these views. Not part of the parameters text: the
    // cook's bytes are those of a cook that searched.
    std::shared_ptr<const QualityRecord> qualityFrom;
    // Grid position of the single-I reference view (column, row); unset = the grid centre.
    std::optional<std::pair<int, int>> reference;
    bool focusMaps = false; // store one focus map per grid cell (docs/asset-format.md)
    int focusMapDivisor =
        4; // their resolution: the view size / divisor (1, 2, 4 or 8; 4 chosen by measurement)
    // Store each view's own disparity when the source has it (a folder's depth/, Asset/FolderViewDepth.hpp:
    // a capture's; docs/asset-format.md "View-disparity section"); how it is coded. Not part of
    // parametersText: the cook adds viewDisparityText to the stored parameters when it writes the section.
    bool viewDisparity = true;
    ViewDisparityCoding viewDisparityCoding;
};

// " view-depth=lossless,10-bit,1/1" (or "vp9-crf20,10-bit,1/1"): what the stored parameters say of a
// view-disparity section.
std::string viewDisparityText(const ViewDisparityCoding& coding);

// "codec=vp9 scheme=single-i crf=26 chroma=444 bit-depth=8 matrix=bt709 range=limited reference=centre
// focus-maps=no": fixed order, every field, the quality actually used (the codec's default resolved), so
// equal settings give equal text. A quality chosen by measurement adds "quality=auto max-loss=0.50" before
// the CRF it chose and "sample-loss=0.31" (what it measured) at the end.
std::string parametersText(const CookSettings& settings);

} // namespace lf::cook
