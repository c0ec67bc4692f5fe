#include "Cook/CookQuality.hpp"

#include "Codec/Encoder.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>

namespace lf::cook {

namespace {

using codec::ChromaFormat;

// From docs/benchmarks.md "Cook quality" (lightfield bench decode, the commands there): keep the two in step.
constexpr std::array kMeasured{
    MeasuredQuality{20, ChromaFormat::Yuv444, 8, 0.0, 0.0, 0.0, 0.0},
};

} // namespace

std::span<const MeasuredQuality> measuredQualities() {
    return kMeasured;
}

std::optional<MeasuredQuality> measuredQuality(const codec::EncodeSettings& settings) {
    if (settings.codec != codec::VideoCodec::Vp9 || settings.scheme != codec::Scheme::SingleI) {
        return std::nullopt;
    }
    const int crf = codec::resolvedCrf(settings);
    for (const MeasuredQuality& row : kMeasured) {
        if (row.crf == crf && row.chroma == settings.chroma && row.bitDepth == settings.bitDepth) {
            return row;
        }
    }
    return std::nullopt;
}

std::string expectedLossText(const codec::EncodeSettings& settings) {
    const std::optional<MeasuredQuality> row = measuredQuality(settings);
    if (!row) {
        return "not measured at these settings (docs/benchmarks.md \"Cook quality\" lists the measured ones)";
    }
    char text[256];
    std::snprintf(text, sizeof text,
                  "rendered novel views lose %.2f dB (hci-cotton), %.2f dB (lego), %.2f dB (bundled captures) "
                  "against the uncooked views (measured, docs/benchmarks.md \"Cook quality\")",
                  row->cottonLossDb, row->legoLossDb, row->capturesLossDb);
    return text;
}

std::string expectedLossText(const codec::StreamDescription& stream, const std::string& cookerParameters) {
    const std::size_t at = cookerParameters.find("crf=");
    if (at == std::string::npos) {
        return "unknown: the cooker parameters give no CRF";
    }
    codec::EncodeSettings settings;
    settings.codec = stream.codec;
    settings.scheme = stream.scheme;
    settings.chroma = stream.chroma;
    settings.bitDepth = stream.bitDepth;
    settings.crf = std::atoi(cookerParameters.c_str() + at + 4);
    return expectedLossText(settings);
}

} // namespace lf::cook
