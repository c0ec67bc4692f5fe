#include "Cook/CookSettings.hpp"

#include "Codec/CodecNames.hpp"
#include "Codec/Encoder.hpp"
#include "Core/Error.hpp"

namespace lf::cook {

codec::EncodeSettings defaultCookEncoding() {
    codec::EncodeSettings settings;
    settings.chroma = codec::ChromaFormat::Yuv444;
    return settings;
}

std::string parametersText(const CookSettings& s) {
    const codec::EncodeSettings& e = s.encode;
    const std::string reference =
        s.reference ? concat(s.reference->first, ",", s.reference->second) : std::string("centre");
    return concat("codec=", codec::codecName(e.codec), " scheme=", codec::schemeLabel(e.scheme, e.gopLength),
                  " crf=", codec::resolvedCrf(e), " chroma=", codec::chromaName(e.chroma),
                  " bit-depth=", e.bitDepth, " matrix=", codec::matrixName(e.matrix),
                  " range=", codec::rangeName(e.range), " reference=", reference,
                  " focus-maps=", s.focusMaps ? concat("1/", s.focusMapDivisor) : std::string("no"));
}

} // namespace lf::cook
