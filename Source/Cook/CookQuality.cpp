#include "Cook/CookQuality.hpp"

#include "Codec/Encoder.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>

namespace lf::cook {

namespace {

using codec::ChromaFormat;

// From docs/benchmarks.md "Cook quality" (lightfield bench decode, the commands there): keep the two in step.
// capturesLossDb: the worse of depth_study and still_life.
constexpr std::array kMeasured{
    MeasuredQuality{14, ChromaFormat::Yuv420, 8, 3.04, 0.47, 0.0, 128.0}, // captures not measured at 14/420
    MeasuredQuality{20, ChromaFormat::Yuv420, 8, 3.64, 0.56, 1.35, 92.1},
    MeasuredQuality{32, ChromaFormat::Yuv420, 8, 5.68, 1.03, 1.75, 42.6},
    MeasuredQuality{14, ChromaFormat::Yuv444, 8, 2.94, 0.15, 0.14, 136.7},
    MeasuredQuality{20, ChromaFormat::Yuv444, 8, 3.49, 0.24, 0.20, 97.8},
    MeasuredQuality{26, ChromaFormat::Yuv444, 8, 4.27, 0.39, 0.27, 67.5},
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
