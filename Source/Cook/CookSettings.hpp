#pragma once
// What a cook does besides reading the light field: the codec settings and the optional focus maps.
// `parametersText` is the one text form of the settings: stored in the .lfa metadata ("cooker
// parameters") and compared by the build-time cook to decide whether to re-cook.
#include "Codec/CodecTypes.hpp"

#include <optional>
#include <string>

namespace lf::cook {

// The cook's codec settings unless told otherwise: the codec's defaults (VP9, single-I, its default CRF)
// with 4:4:4 chroma, which the measurement chose over 4:2:0 (docs/benchmarks.md "Cook quality": on lego and
// the bundled captures 4:4:4 at CRF 26 renders better than 4:2:0 at CRF 14 in about half the bytes).
codec::EncodeSettings defaultCookEncoding();

struct CookSettings {
    codec::EncodeSettings encode = defaultCookEncoding();
    // Grid position of the single-I reference view (column, row); unset = the grid centre.
    std::optional<std::pair<int, int>> reference;
    bool focusMaps = false; // store one focus map per grid cell (docs/asset-format.md)
    int focusMapDivisor =
        4; // their resolution: the view size / divisor (1, 2, 4 or 8; 4 chosen by measurement)
};

// "codec=vp9 scheme=single-i crf=26 chroma=444 bit-depth=8 matrix=bt709 range=limited reference=centre
// focus-maps=no": fixed order, every field, the quality actually used (the codec's default resolved), so
// equal settings give equal text.
std::string parametersText(const CookSettings& settings);

} // namespace lf::cook
