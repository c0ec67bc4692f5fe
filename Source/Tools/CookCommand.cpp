// lightfield cook: a light field folder -> an .lfa asset (docs/asset-format.md), for build pipelines.
#include "Codec/CodecNames.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Core/Metrics.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ProgressBar.hpp"
#include "Tools/ValueParsing.hpp"

#include <cstdio>
#include <limits>
#include <memory>
#include <string>

namespace lf::tools {

namespace {

ArgumentParser cookParser() {
    ArgumentParser parser(
        "lightfield cook", "IN OUT.lfa [options]",
        "Encodes a light field folder into one .lfa asset: every view one packet of a video stream\n"
        "(single-I scheme: the reference view is the only intra frame), with optional precomputed\n"
        "focus maps. Cooking the same folder with the same options gives the same bytes.");
    parser.positional("IN", "light field folder (see docs/datasets.md)")
        .positional("OUT", "the .lfa file to write (atomically)");
    parser.section("codec")
        .option("codec", "vp9|hevc", "video codec (default vp9)")
        .option("scheme", "S", "single-i (default), all-i, gop:N (an intra frame every N views), one-gop")
        .option("crf", "N", "quality, 1..63 (vp9) or 1..51 (hevc), lower is better; default: the codec's")
        .option("reference", "C,R", "the single-I reference view (default: the grid centre)")
        .option("chroma", "420|444", "chroma subsampling (default 420)")
        .option("bit-depth", "8|10", "bits per sample (default 8)")
        .option("matrix", "bt601|bt709", "YUV matrix (default bt709)")
        .option("yuv-range", "limited|full", "YUV code range (default limited)");
    parser.section("check").flag("verify", "decode every view back and report its PSNR against the input");
    parser.section("focus maps")
        .flag("focus-maps", "store one focus map per grid cell (the view at each cell centre, CPU renderer)")
        .option("focus-map-scale", "S", "their resolution: 1, 1/2, 1/4 or 1/8 of the view (default 1)");
    addDatasetOptions(parser);
    return parser;
}

codec::Scheme readScheme(const std::string& text, int& gopLength) {
    if (text == "single-i") {
        return codec::Scheme::SingleI;
    }
    if (text == "all-i" || text == "all-intra") {
        return codec::Scheme::AllIntra;
    }
    if (text == "one-gop") {
        return codec::Scheme::OneGop;
    }
    if (text.rfind("gop:", 0) == 0) {
        gopLength = parseInt("scheme", text.substr(4), 1, 64 * 64);
        return codec::Scheme::Gop;
    }
    throw UsageError("--scheme expects single-i, all-i, gop:N or one-gop, got '" + text + "'");
}

cook::CookSettings readCookSettings(const ParsedArguments& parsed) {
    cook::CookSettings settings;
    codec::EncodeSettings& e = settings.encode;
    if (const auto text = parsed.value("codec")) {
        e.codec =
            parseChoice("codec", *text, "vp9|hevc") == 0 ? codec::VideoCodec::Vp9 : codec::VideoCodec::Hevc;
    }
    if (const auto text = parsed.value("scheme")) {
        e.scheme = readScheme(*text, e.gopLength);
    }
    if (const auto text = parsed.value("crf")) {
        e.crf = parseInt("crf", *text, 1, e.codec == codec::VideoCodec::Vp9 ? 63 : 51);
    }
    if (const auto text = parsed.value("reference")) {
        settings.reference = parseViewIndex("reference", *text);
    }
    if (const auto text = parsed.value("chroma")) {
        e.chroma = parseChoice("chroma", *text, "420|444") == 0 ? codec::ChromaFormat::Yuv420
                                                                : codec::ChromaFormat::Yuv444;
    }
    if (const auto text = parsed.value("bit-depth")) {
        e.bitDepth = parseChoice("bit-depth", *text, "8|10") == 0 ? 8 : 10;
    }
    if (const auto text = parsed.value("matrix")) {
        e.matrix = parseChoice("matrix", *text, "bt601|bt709") == 0 ? codec::YuvMatrix::Bt601
                                                                    : codec::YuvMatrix::Bt709;
    }
    if (const auto text = parsed.value("yuv-range")) {
        e.range = parseChoice("yuv-range", *text, "limited|full") == 0 ? codec::YuvRange::Limited
                                                                       : codec::YuvRange::Full;
    }
    settings.focusMaps = parsed.has("focus-maps");
    if (const auto text = parsed.value("focus-map-scale")) {
        if (!settings.focusMaps) {
            throw UsageError("--focus-map-scale applies with --focus-maps only");
        }
        settings.focusMapDivisor = parseMapScale("focus-map-scale", *text);
    }
    return settings;
}

// One bar per stage, replaced when the stage changes.
class StageBars {
public:
    cook::CookProgress callback() {
        return [this](const char* stage, int done, int total) {
            if (stage != stage_) {
                bar_.reset();
                bar_ = std::make_unique<ProgressBar>(std::string(stage));
                stage_ = stage;
            }
            bar_->update(done, total);
        };
    }

private:
    std::string stage_;
    std::unique_ptr<ProgressBar> bar_;
};

// Decoded views against the inputs: what the codec settings cost in quality.
void verify(const std::string& input, const std::string& output, LoadOptions load) {
    const LightField original = loadLightField(input, load);
    LightField decoded;
    {
        ProgressBar bar("verifying");
        decoded = cook::decodeLightField(lfa::Reader::open(output), bar.callback());
    }
    double sum = 0.0, worst = std::numeric_limits<double>::infinity();
    int worstView = 0;
    for (std::size_t i = 0; i < original.views.size(); ++i) {
        const double value = psnr(toFloat(original.views[i]), toFloat(decoded.views[i]));
        sum += value;
        if (value < worst) {
            worst = value;
            worstView = int(i);
        }
    }
    const int columns = original.grid.columns;
    std::printf("verify: decoded views against the inputs: mean PSNR %.2f dB, worst %.2f dB (view %d,%d)\n",
                sum / double(original.views.size()), worst, worstView % columns, worstView / columns);
}

} // namespace

int runCook(std::span<const std::string> arguments) {
    const ArgumentParser parser = cookParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    const cook::CookSettings settings = readCookSettings(parsed);
    const std::string& input = parsed.positionals[0];
    const std::string& output = parsed.positionals[1];
    cook::CookResult result;
    {
        StageBars bars;
        result = cook::cookFolder(input, output, settings, readLoadOptions(parsed), bars.callback());
    }
    std::printf("wrote %s: %llu bytes (%llu in packets), %.1fx smaller than the views as RGBA8\n",
                output.c_str(), (unsigned long long)result.fileBytes, (unsigned long long)result.packetBytes,
                double(result.decodedBytes) / double(std::max<std::uint64_t>(result.fileBytes, 1)));
    std::printf("settings: %s\n", cook::parametersText(settings).c_str());
    if (parsed.has("verify")) {
        verify(input, output, readLoadOptions(parsed));
    }
    return 0;
}

} // namespace lf::tools
