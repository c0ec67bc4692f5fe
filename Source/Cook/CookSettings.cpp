#include "Cook/CookSettings.hpp"

#include "Codec/CodecNames.hpp"
#include "Codec/Encoder.hpp"
#include "Core/Error.hpp"

#include <cmath>
#include <cstdio>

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
    char maxLoss[32] = "", sampleLoss[32] = "";
    if (s.maxLossDb) {
        std::snprintf(maxLoss, sizeof maxLoss, " quality=auto max-loss=%.2f", *s.maxLossDb);
    }
    if (s.sampleLossDb) {
        const double hundredths = std::round(*s.sampleLossDb * 100.0); // never "-0.00"
        std::snprintf(sampleLoss, sizeof sampleLoss, " sample-loss=%.2f",
                      (hundredths == 0.0 ? 0.0 : hundredths) / 100.0);
    }
    return concat("codec=", codec::codecName(e.codec), " scheme=", codec::schemeLabel(e.scheme, e.gopLength),
                  maxLoss, " crf=", codec::resolvedCrf(e), " chroma=", codec::chromaName(e.chroma),
                  " bit-depth=", e.bitDepth, " matrix=", codec::matrixName(e.matrix),
                  " range=", codec::rangeName(e.range), " reference=", reference,
                  " focus-maps=", s.focusMaps ? concat("1/", s.focusMapDivisor) : std::string("no"),
                  sampleLoss);
}

std::string viewDisparityText(const ViewDisparityCoding& coding) {
    return concat(" view-depth=", coding.lossless ? std::string("lossless") : concat("vp9-crf", coding.crf),
                  ",", coding.bitDepth, "-bit,1/", coding.divisor);
}

} // namespace lf::cook
