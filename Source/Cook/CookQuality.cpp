#include "Cook/CookQuality.hpp"

#include "Codec/Encoder.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string_view>

namespace lf::cook {

namespace {

using codec::ChromaFormat;

// docs/benchmarks.md "Cook quality" (session 5's table: the two `bench decode` baselines over the stride-4
// protocol on the datasets and stride 2 on the captures, rendered with today's 16-hypothesis renderer), as
// losses in dB: keep the two in step. The captures' figure is the worse of depth_study and still_life. Rows
// measured with older renderers (4:2:0, CRF 14) are gone: the renderer's own gain moved every loss (CRF 26 /
// 4:4:4 on cotton 4.27 -> 5.88 dB), so their figures no longer describe what a cook gives.
constexpr std::array kMeasured{
    MeasuredQuality{20, ChromaFormat::Yuv444, 8, 4.99, 0.31, 0.22},
    MeasuredQuality{26, ChromaFormat::Yuv444, 8, 5.88, 0.56, 0.32},
};

// The text after " key=" (or at the start) in the cooker's parameters text, up to the next space.
std::optional<std::string_view> parameterValue(const std::string& parameters, const std::string& name) {
    const std::string key = name + "=";
    std::size_t at = parameters.find(key);
    while (at != std::string::npos && at != 0 && parameters[at - 1] != ' ') {
        at = parameters.find(key, at + 1);
    }
    if (at == std::string::npos) {
        return std::nullopt;
    }
    const std::string_view rest = std::string_view(parameters).substr(at + key.size());
    return rest.substr(0, rest.find(' '));
}

std::optional<double> parameterNumber(const std::string& parameters, const std::string& name) {
    const std::optional<std::string_view> text = parameterValue(parameters, name);
    if (!text || text->empty()) {
        return std::nullopt;
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), value);
    if (error != std::errc{} || end != text->data() + text->size()) {
        return std::nullopt;
    }
    return value;
}

// The integer after "crf=" in the cooker's parameters text (CookSettings.hpp's parametersText).
std::optional<int> parameterCrf(const std::string& parameters) {
    const std::string key = "crf=";
    std::size_t at = parameters.find(key);
    while (at != std::string::npos && at != 0 && parameters[at - 1] != ' ') {
        at = parameters.find(key, at + 1);
    }
    if (at == std::string::npos) {
        return std::nullopt;
    }
    const char* first = parameters.data() + at + key.size();
    const char* last = parameters.data() + parameters.size();
    int crf = 0;
    const auto [end, error] = std::from_chars(first, last, crf);
    if (error != std::errc{} || (end != last && *end != ' ')) {
        return std::nullopt;
    }
    return crf;
}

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
        return "expected loss not measured at these settings (docs/benchmarks.md \"Cook quality\" lists the "
               "measured ones)";
    }
    char text[256];
    std::snprintf(text, sizeof text,
                  "rendered novel views lose %.2f dB on hci-cotton, %.2f dB on lego, %.2f dB on the bundled "
                  "captures against the uncooked views (measured: docs/benchmarks.md \"Cook quality\")",
                  row->cottonLossDb, row->legoLossDb, row->capturesLossDb);
    return text;
}

std::string expectedLossText(const CookSettings& settings) {
    if (!settings.sampleLossDb) {
        return expectedLossText(settings.encode);
    }
    const double target = settings.maxLossDb.value_or(kDefaultMaxLossDb);
    char text[320];
    std::snprintf(
        text, sizeof text,
        "chosen by measurement: CRF %d, %d-bit; novel views rendered from a sample of the decoded "
        "views %s %.2f dB against the uncooked ones (target %.2f dB%s; docs/asset-format.md "
        "\"Cook quality\")",
        codec::resolvedCrf(settings.encode), settings.encode.bitDepth,
        *settings.sampleLossDb < 0.0 ? "gain" : "lose", std::abs(*settings.sampleLossDb), target,
        *settings.sampleLossDb <= target ? "" : ", missed: no candidate met it, this is the lowest loss");
    return text;
}

std::string expectedLossText(const codec::StreamDescription& stream, const std::string& cookerParameters) {
    const std::optional<int> crf = parameterCrf(cookerParameters);
    if (!crf) {
        return "expected loss unknown: the cooker parameters give no CRF";
    }
    CookSettings settings;
    settings.encode.codec = stream.codec;
    settings.encode.scheme = stream.scheme;
    settings.encode.chroma = stream.chroma;
    settings.encode.bitDepth = stream.bitDepth;
    settings.encode.crf = *crf;
    settings.maxLossDb = parameterNumber(cookerParameters, "max-loss");
    settings.sampleLossDb = parameterNumber(cookerParameters, "sample-loss");
    return expectedLossText(settings);
}

} // namespace lf::cook
