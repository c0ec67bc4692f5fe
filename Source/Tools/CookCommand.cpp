// lightfield cook: a light field folder -> an .lfa asset (docs/asset-format.md), for build pipelines.
#include "Codec/CodecNames.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Core/Metrics.hpp"
#include "Core/ProgressBar.hpp"
#include "Tools/CodecOptions.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <cstdio>
#include <limits>
#include <memory>
#include <string>

namespace lf::tools {

namespace {

struct CookArguments {
    std::string input;
    std::string output;
    cook::CookSettings settings;
    SchemeChoice scheme;
    std::optional<int> focusMapDivisor;
    bool verify = false;
    LoadOptions load;
};

Command declare(CookArguments& a) {
    codec::EncodeSettings& e = a.settings.encode;
    Command command(
        "lightfield cook", "encode a light field folder into an .lfa asset",
        "Encodes a light field folder into one .lfa asset: every view one packet of a video stream\n"
        "(single-I scheme: the reference view is the only intra frame), with optional precomputed\n"
        "focus maps. Cooking the same folder with the same options gives the same bytes.");
    command.argument("IN", a.input, "light field folder (see docs/datasets.md)")
        .argument("OUT", a.output, "the .lfa file to write (atomically)")
        .section("codec")
        .choice("codec", e.codec, codec::codecNames(), "video codec")
        .value(
            "scheme", "S", a.scheme,
            [](const std::string& text) { return parseSchemeChoice("scheme", text); },
            "single-i, all-intra (all-i), gop-N or gop:N (an intra frame every N views), one-gop")
        .defaultText("single-i")
        .integer("crf", "N", e.crf, {1, codec::maxCrf(codec::VideoCodec::Vp9)},
                 concat("quality, lower is better (at most ", codec::maxCrf(codec::VideoCodec::Hevc),
                        " for hevc)"))
        .defaultText("the codec's")
        .value(
            "reference", "C,R", a.settings.reference,
            [](const std::string& text) { return cli::parseViewIndex("reference", text); },
            "the single-I reference view")
        .defaultText("the grid centre");
    addPixelFormatOptions(command, e.chroma, e.bitDepth);
    command.choice("matrix", e.matrix, codec::matrixNames(), "YUV matrix")
        .choice("yuv-range", e.range, codec::rangeNames(), "YUV code range")
        .section("check")
        .flag("verify", a.verify, "decode every view back and report its PSNR against the input")
        .section("focus maps")
        .flag("focus-maps", a.settings.focusMaps,
              "store one focus map per grid cell (the view at each cell centre, CPU renderer)")
        .choice("focus-map-scale", a.focusMapDivisor, mapScaleNames(),
                "their resolution relative to the view")
        .defaultText("1")
        .check([&a] {
            requireCrfFits("crf", a.settings.encode.crf, a.settings.encode.codec);
            a.settings.encode.scheme = a.scheme.scheme;
            if (a.scheme.scheme == codec::Scheme::Gop) {
                a.settings.encode.gopLength = a.scheme.gopLength;
            }
            if (a.focusMapDivisor) {
                if (!a.settings.focusMaps) {
                    throw UsageError("--focus-map-scale applies with --focus-maps only");
                }
                a.settings.focusMapDivisor = *a.focusMapDivisor;
            }
        });
    addDatasetOptions(command, a.load);
    return command;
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

int run(const CookArguments& a) {
    const cook::CookSettings& settings = a.settings;
    const std::string& input = a.input;
    const std::string& output = a.output;
    cook::CookResult result;
    {
        StageBars bars;
        result = cook::cookFolder(input, output, settings, a.load, bars.callback());
    }
    std::printf("wrote %s: %llu bytes (%llu in packets), %.1fx smaller than the views as RGBA8\n",
                output.c_str(), (unsigned long long)result.fileBytes, (unsigned long long)result.packetBytes,
                double(result.decodedBytes) / double(std::max<std::uint64_t>(result.fileBytes, 1)));
    std::printf("settings: %s\n", cook::parametersText(settings).c_str());
    if (a.verify) {
        verify(input, output, a.load);
    }
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> cookCommand() {
    return std::make_unique<cli::DeclaredCommand<CookArguments>>(declare, run);
}

} // namespace lf::tools
