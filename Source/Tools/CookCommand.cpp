// lightfield cook: a light field folder -> an .lfa asset (docs/asset-format.md), for build pipelines; or one
// shard of it (a partial cook, --shard K/N), or the merge of the partials (--merge).
#include "Codec/CodecNames.hpp"
#include "Cook/CookMerge.hpp"
#include "Cook/CookQuality.hpp"
#include "Cook/Cooker.hpp"
#include "Cook/LfaLightField.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/ProgressBar.hpp"
#include "Tools/CodecOptions.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace lf::tools {

namespace {

enum class QualityMode { Auto, Fixed };
using namespace std::string_view_literals;
constexpr std::array kQualityModes{std::pair{QualityMode::Auto, "auto"sv},
                                   std::pair{QualityMode::Fixed, "fixed"sv}};

struct CookArguments {
    CookArguments() { settings.encode.bitDepth = 0; } // 0 until --bit-depth is given (see the check)
    std::vector<std::string> paths;                   // IN OUT; with --merge PARTS... OUT
    cook::CookSettings settings;
    std::optional<QualityMode> quality;
    std::optional<double> maxLoss;
    SchemeChoice scheme;
    std::optional<int> focusMapDivisor;
    bool noViewDepth = false;
    std::optional<int> viewDepthDivisor, viewDepthBits, viewDepthCrf;
    bool verify = false;
    LoadOptions load;
    std::optional<cook::Shard> shard;
    bool merge = false;
    bool chooseQuality = false;             // OUT is a quality choice (--choose-quality)
    std::optional<std::string> qualityFrom; // a choice to encode with (--quality-from)
    std::optional<std::string> depfile;
};

cook::Shard readShard(const std::string& text) {
    try {
        return cook::parseShard(text);
    } catch (const Error& error) {
        throw UsageError(std::string("--") + error.what());
    }
}

// The rules between the positionals and the sharding options.
void checkShardingUsage(CookArguments& a) {
    if (!a.merge) {
        if (a.paths.size() != 2) {
            throw UsageError(concat("'lightfield cook' takes IN and OUT (or --merge PARTS... OUT), got ",
                                    a.paths.size(), " argument(s)"));
        }
        if (a.shard && a.settings.encode.scheme != codec::Scheme::SingleI) {
            throw UsageError(
                "--shard needs --scheme single-i (only there does every view depend on the reference alone)");
        }
        if (a.shard && a.verify) {
            throw UsageError("--verify checks a whole asset: verify the merged file, not a shard");
        }
        if (a.chooseQuality && (a.shard || a.verify || a.qualityFrom)) {
            throw UsageError(concat("--choose-quality writes only the quality choice: it does not go with --",
                                    a.shard    ? "shard"
                                    : a.verify ? "verify"
                                               : "quality-from"));
        }
        return;
    }
    if (a.paths.size() < 2) {
        throw UsageError("--merge takes the partial cooks, then the .lfa to write (PARTS... OUT)");
    }
    if (a.shard || a.verify || a.depfile || a.chooseQuality) {
        throw UsageError(concat("--",
                                a.shard     ? "shard"
                                : a.verify  ? "verify"
                                : a.depfile ? "depfile"
                                            : "choose-quality",
                                " does not apply to --merge"));
    }
    if (a.quality || a.maxLoss || a.qualityFrom ||
        cook::parametersText(a.settings) != cook::parametersText(cook::CookSettings{})) {
        throw UsageError("--merge takes no cook settings: the parts carry theirs (and must agree)");
    }
}

void checkViewDepthUsage(CookArguments& a) {
    cook::ViewDisparityCoding& coding = a.settings.viewDisparityCoding;
    const bool coded = a.viewDepthDivisor || a.viewDepthBits || a.viewDepthCrf;
    if (a.noViewDepth && coded) {
        throw UsageError("--no-view-depth does not go with the view depth's coding options");
    }
    const int bits = a.viewDepthBits.value_or(coding.bitDepth);
    if (bits != 8 && bits != 10 && (bits != 12 || a.viewDepthCrf)) {
        throw UsageError(concat("--view-depth-bits must be 8 or 10", a.viewDepthCrf ? "" : " or 12", ", got ",
                                bits, a.viewDepthCrf ? " (VP9 codes 8 or 10)" : ""));
    }
    if (a.merge && (a.noViewDepth || coded)) {
        throw UsageError("--merge takes no cook settings: the parts carry theirs (and must agree)");
    }
    a.settings.viewDisparity = !a.noViewDepth;
    coding.divisor = a.viewDepthDivisor.value_or(coding.divisor);
    coding.bitDepth = a.viewDepthBits.value_or(coding.bitDepth);
    coding.crf = a.viewDepthCrf.value_or(coding.crf);
    coding.lossless = !a.viewDepthCrf;
}

// --quality auto (the default) chooses the CRF, and the bit depth unless --bit-depth is given; --crf means
// a fixed quality.
void checkQualityUsage(CookArguments& a) {
    codec::EncodeSettings& e = a.settings.encode;
    const bool bitDepthGiven = e.bitDepth != 0;
    if (!bitDepthGiven) {
        e.bitDepth = 8;
    }
    const QualityMode mode = a.quality.value_or(e.crf != 0 ? QualityMode::Fixed : QualityMode::Auto);
    if (mode == QualityMode::Auto && e.crf != 0) {
        throw UsageError("--crf gives a fixed quality: it does not go with --quality auto");
    }
    if (mode == QualityMode::Fixed) {
        if (a.maxLoss) {
            throw UsageError("--max-loss applies with --quality auto only");
        }
        a.settings.maxLossDb.reset();
        return;
    }
    a.settings.maxLossDb = a.maxLoss.value_or(cook::kDefaultMaxLossDb);
    a.settings.chooseBitDepth = !bitDepthGiven;
}

Command declare(CookArguments& a) {
    codec::EncodeSettings& e = a.settings.encode;
    Command command(
        "lightfield cook", "encode a light field folder into an .lfa asset",
        "Encodes a light field folder into one .lfa asset: every view one packet of a video stream\n"
        "(single-I scheme: the reference view is the only intra frame), with optional precomputed\n"
        "focus maps. Cooking the same folder with the same options gives the same bytes.");
    command
        .arguments("IN OUT", a.paths,
                   "the light field folder (see docs/datasets.md) and the .lfa to write (atomically); with "
                   "--shard OUT is the partial cook; with --merge: the partial cooks, then the .lfa")
        .required()
        .section("sharding (docs/asset-format.md, \"Partial cooks\")")
        .value("shard", "K/N", a.shard, readShard,
               "cook only shard K of N (single-I): the reference, the K-th run of the other views and of the "
               "cells, reading only the views those need; OUT is a partial cook for --merge")
        .flag("merge", a.merge,
              "join partial cooks (every shard 1..N once, any order) into OUT; refuses parts that disagree")
        .outputFile("depfile", a.depfile,
                    "also write a Makefile-style dependency file: OUT and every input file the cook read")
        .section("quality (docs/asset-format.md, \"Cook quality\")")
        .choice(
            "quality", a.quality, cli::NameTable<QualityMode>(kQualityModes),
            "auto: the CRF and bit depth of the fewest bytes whose novel views, rendered from the decoded "
            "views of a sample about the reference (9 x 9 at stride 4, or 5 x 5 at stride 2 on smaller "
            "grids), lose at most --max-loss dB against the "
            "uncooked ones (single-I, grids of 3 x 3 views or more); fixed: --crf and --bit-depth as given")
        .defaultText("auto, or fixed when --crf is given")
        .number("max-loss", "DB", a.maxLoss, {0.0, 60.0}, "the loss --quality auto allows")
        .defaultText(concat(cook::kDefaultMaxLossDb, " dB"))
        .flag(
            "choose-quality", a.chooseQuality,
            "run only the choice of the quality and write it to OUT (a small text file) for --quality-from: "
            "the shards of an auto cook then need not each search (with a fixed quality the file says so)")
        .text("quality-from", "FILE", a.qualityFrom,
              "encode with the quality FILE chose (--choose-quality, the same settings) instead of choosing "
              "it again; refused when FILE was chosen for other settings or other sample views")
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
    command.defaultText("8, or chosen by --quality auto")
        .choice("matrix", e.matrix, codec::matrixNames(), "YUV matrix")
        .choice("yuv-range", e.range, codec::rangeNames(), "YUV code range")
        .section("check")
        .flag("verify", a.verify, "decode every view back and report its PSNR against the input")
        .section("focus maps")
        .flag("focus-maps", a.settings.focusMaps,
              "store one focus map per grid cell (the view at each cell centre, CPU renderer)")
        .choice("focus-map-scale", a.focusMapDivisor, mapScaleNames(),
                "their resolution relative to the view")
        .defaultText(concat("1/", a.settings.focusMapDivisor))
        .section("view depth (docs/asset-format.md, \"View-disparity section\")")
        .flag("no-view-depth", a.noViewDepth,
              "store no per-view disparity (by default the input folder's depth/, which lightfield capture "
              "writes, is stored for the node's box)")
        .choice("view-depth-scale", a.viewDepthDivisor, mapScaleNames(),
                "its resolution relative to the view")
        .defaultText(concat("1/", a.settings.viewDisparityCoding.divisor))
        .integer("view-depth-bits", "N", a.viewDepthBits, {8, 12},
                 "its codes' bit depth: 8, 10 or (lossless) 12")
        .defaultText(concat(a.settings.viewDisparityCoding.bitDepth))
        .integer("view-depth-crf", "N", a.viewDepthCrf, {1, codec::maxCrf(codec::VideoCodec::Vp9)},
                 "code it lossy, as VP9 single-I video at this quality (8 or 10 bits), instead of lossless")
        .defaultText("lossless")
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
            checkViewDepthUsage(a);
            checkQualityUsage(a);
            checkShardingUsage(a);
        });
    addDatasetOptions(command, a.load);
    return command;
}

// One bar per stage, replaced when the stage changes (count, rate and time left on a terminal), and what
// each stage did, for the one-line summary a log gets instead of the bars.
class StageBars {
public:
    static const char* unitOf(const std::string& stage) {
        return stage == "focus maps"         ? "cells"
               : stage == "choosing quality" ? "candidates"
               : stage == "writing"          ? ""
                                             : "views";
    }
    ~StageBars() { finishStage(); }

    cook::CookProgress callback() {
        return [this](const char* stage, int done, int total) {
            if (stage != stage_) {
                finishStage();
                const std::string name(stage);
                const char* unit = unitOf(name);
                bar_ = std::make_unique<ProgressBar>(name, ProgressStyle{unit, false});
                stage_ = stage;
            }
            done_ = done;
            bar_->update(done, total);
        };
    }
    ProgressCallback callback(const char* stage) {
        return [this, stage, progress = callback()](int done, int total) {
            progress(stage, done, total);
        };
    }

    // "loading 1.2 s (81 views), encoding 12.0 s (81 views, 6.8/s), writing 0.1 s; 13.4 s in all"
    std::string summary() {
        finishStage();
        std::string text;
        double total = 0.0;
        for (const Stage& s : stages_) {
            text += concat(text.empty() ? "" : ", ", s.name, " ", formatSeconds(s.seconds));
            if (!s.unit.empty()) {
                text += concat(" (", s.done, " ", s.unit);
                if (s.seconds > 0.0 && s.name != "loading") {
                    char rate[32];
                    std::snprintf(rate, sizeof rate, ", %.1f/s", double(s.done) / s.seconds);
                    text += rate;
                }
                text += ")";
            }
            total += s.seconds;
        }
        return text + "; " + formatSeconds(total) + " in all";
    }

private:
    struct Stage {
        std::string name, unit;
        int done = 0;
        double seconds = 0.0;
    };
    static std::string formatSeconds(double seconds) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f s", seconds);
        return text;
    }
    void finishStage() {
        if (bar_) {
            const std::string unit = unitOf(stage_);
            stages_.push_back({stage_, unit, done_, bar_->seconds()});
            bar_.reset();
        }
    }
    std::string stage_;
    int done_ = 0;
    std::unique_ptr<ProgressBar> bar_;
    std::vector<Stage> stages_;
};

// "OUT: in1 in2 ...": what a build tool (Ninja, Make) re-runs the step for.
void writeDependencyFile(const std::string& path, const std::string& output,
                         const std::vector<std::filesystem::path>& inputs) {
    const auto escaped = [](const std::string& text) {
        std::string out;
        for (const char c : text) {
            if (c == ' ' || c == '#' || c == '\\') {
                out += '\\';
            }
            out += c == '$' ? std::string("$$") : std::string(1, c);
        }
        return out;
    };
    std::string text = escaped(std::filesystem::absolute(output).string()) + ":";
    for (const std::filesystem::path& input : inputs) {
        text += " \\\n  " + escaped(std::filesystem::absolute(input).string());
    }
    writeTextFileAtomically(path, text + "\n");
}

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

// The view-disparity section's bytes and, for a whole cook, what its coding changed (docs/benchmarks.md).
void printViewDepth(const cook::CookResult& result) {
    if (result.viewDisparityBytes == 0) {
        return;
    }
    const cook::ViewDisparityCoding& c = result.settings.viewDisparityCoding;
    std::printf("view depth: %llu bytes (%.1f%% of the views' packets), %d-bit codes, %s, 1/%d of the view\n",
                (unsigned long long)result.viewDisparityBytes,
                100.0 * double(result.viewDisparityBytes) /
                    double(std::max<std::uint64_t>(result.packetBytes, 1)),
                c.bitDepth, c.lossless ? "lossless" : concat("VP9 CRF ", c.crf).c_str(), c.divisor);
    if (const auto& e = result.viewDisparityError) {
        std::printf(
            "view depth error (hypothesis steps of 32 over the focus range; %llu samples in range): max "
            "%.3f, p99 %.3f, mean %.4f; at silhouettes (%llu): max %.3f, p99 %.3f; beyond the range "
            "decoded inside it: %llu\n",
            (unsigned long long)e->samples, e->max, e->p99, e->mean, (unsigned long long)e->silhouetteSamples,
            e->silhouetteMax, e->silhouetteP99, (unsigned long long)e->beyondInside);
    }
}

int runMerge(const CookArguments& a) {
    const std::vector<std::filesystem::path> parts(a.paths.begin(), a.paths.end() - 1);
    const std::string& output = a.paths.back();
    StageBars bars;
    const cook::MergeResult result = cook::mergeFiles(parts, output, bars.callback("merging"));
    std::printf("merged %d parts into %s: %llu bytes, %d views, %d focus-map cells\n", result.parts,
                output.c_str(), (unsigned long long)result.fileBytes, result.views, result.cells);
    std::printf("time: %s\n", bars.summary().c_str());
    return 0;
}

// "CRF 18, 10-bit: the sample's novel views lose 0.44 dB (target 0.50 dB)", or why nothing was chosen.
std::string choiceText(const cook::QualityRecord& record, const cook::CookSettings& settings) {
    if (!record.chosen) {
        return settings.maxLossDb ? "nothing to choose: this cook encodes at a fixed quality (--quality auto "
                                    "needs single-I and a grid of 3 x 3 views or more to measure)"
                                  : "nothing to choose: the quality is fixed (--quality fixed or --crf)";
    }
    char text[160];
    std::snprintf(text, sizeof text,
                  "CRF %d, %d-bit: the sample's novel views lose %.2f dB (target %.2f dB%s)",
                  record.chosen->crf, record.chosen->bitDepth, record.chosen->lossDb, *settings.maxLossDb,
                  record.chosen->met ? "" : ", not met: the lowest loss measured");
    return text;
}

int runChooseQuality(const CookArguments& a) {
    const std::string& input = a.paths[0];
    const std::string& output = a.paths[1];
    StageBars bars;
    const cook::QualityChoiceResult result =
        cook::chooseQualityFile(input, output, a.settings, a.load, bars.callback());
    std::printf("wrote the quality choice for %s to %s: %s\n", input.c_str(), output.c_str(),
                choiceText(result.record, a.settings).c_str());
    if (!result.record.tried.empty()) {
        std::printf("  %4s %5s %13s %9s %11s\n", "crf", "bits", "sample bytes", "loss dB", "decoded dB");
        for (const cook::QualityCandidate& c : result.record.tried) {
            std::printf("  %4d %5d %13llu %9.3f %11.2f\n", c.crf, c.bitDepth,
                        (unsigned long long)c.sampleBytes, c.lossDb, c.decodedPsnr);
        }
    }
    std::printf("time: %s\n", bars.summary().c_str());
    if (a.depfile) {
        writeDependencyFile(*a.depfile, output, result.inputs);
    }
    return 0;
}

int run(const CookArguments& a) {
    if (a.merge) {
        return runMerge(a);
    }
    if (a.chooseQuality) {
        return runChooseQuality(a);
    }
    cook::CookSettings settings = a.settings;
    if (a.qualityFrom) {
        settings.qualityFrom =
            std::make_shared<const cook::QualityRecord>(cook::readQualityRecord(*a.qualityFrom));
    }
    const std::string& input = a.paths[0];
    const std::string& output = a.paths[1];
    cook::CookResult result;
    StageBars bars;
    result = cook::cookFolder(input, output, settings, a.load, bars.callback(), a.shard);
    if (a.shard) {
        std::printf(
            "wrote shard %d/%d of %s to %s: %llu bytes, %d views (with the reference), %d focus-map cells, "
            "from %zu input files\n",
            a.shard->index, a.shard->count, input.c_str(), output.c_str(),
            (unsigned long long)result.fileBytes, result.views, result.cells, result.inputs.size());
    } else {
        std::printf("wrote %s: %llu bytes (%llu in the views' packets, %llu in focus maps, %llu in view "
                    "depth), %.1fx "
                    "smaller than the views as RGBA8\n",
                    output.c_str(), (unsigned long long)result.fileBytes,
                    (unsigned long long)result.packetBytes, (unsigned long long)result.focusMapBytes,
                    (unsigned long long)result.viewDisparityBytes,
                    double(result.decodedBytes) / double(std::max<std::uint64_t>(result.fileBytes, 1)));
    }
    std::printf("settings: %s\n", cook::parametersText(result.settings).c_str());
    printViewDepth(result);
    if (settings.maxLossDb && !result.settings.maxLossDb) {
        std::printf("quality: fixed (--quality auto needs single-I and a grid of 3 x 3 views or more to "
                    "measure): ");
    } else {
        std::printf("quality: ");
    }
    std::printf("%s\n", cook::expectedLossText(result.settings).c_str());
    std::printf("time: %s\n", bars.summary().c_str());
    if (a.depfile) {
        writeDependencyFile(*a.depfile, output, result.inputs);
    }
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
