// lightfield bench decode: the options of the decode benchmark (docs/cli.md) and its outputs.
#include "Codec/CodecNames.hpp"
#include "Codec/FfmpegLog.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/BenchDecode.hpp"
#include "Tools/BenchDecodeReport.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"

#include <cstdio>

namespace lf::tools {

namespace {

struct BenchDecodeArguments {
    DecodeBenchPlan plan;
    int seed = 1;
    std::optional<std::string> json;
    std::optional<std::string> csv;
};

Command declare(BenchDecodeArguments& a) {
    DecodeBenchPlan& p = a.plan;
    Command command(
        "lightfield bench decode", "video schemes: random-view decode time, size, decoded and rendered PSNR",
        "Encodes every dataset with every codec, CRF and scheme, then measures the stream size, the\n"
        "median decode time of random views after the centre view is decoded (single-I keeps it as\n"
        "the reference; GOP schemes decode from their GOP's intra frame), the PSNR of every decoded\n"
        "view, and the PSNR of stride-K novel views rendered from decoded inputs (the thesis'\n"
        "Table 2.3 protocol). Lists are comma-separated or repeated options.");
    command.arguments("DATASET", p.datasets, "light field folders or .lfa assets")
        .required()
        .choiceList("codec", p.codecs, codec::codecNames(), "video codecs")
        .list(
            "scheme", "LIST", p.schemes,
            [](const std::string& text) { return parseSchemeChoice("scheme", text); },
            "schemes: single-i, all-intra, gop-N, one-gop")
        .defaultText(cli::joinList(p.schemes, ",", schemeChoiceName))
        .integerList("crf-vp9", "LIST", p.vp9Crfs, {1, codec::maxCrf(codec::VideoCodec::Vp9)},
                     "VP9 qualities")
        .integerList("crf-hevc", "LIST", p.hevcCrfs, {1, codec::maxCrf(codec::VideoCodec::Hevc)},
                     "HEVC qualities");
    addPixelFormatOptions(command, p.chroma, p.bitDepth);
    command.integer("random-views", "N", p.randomViews, {1, 10000}, "timed random views per repeat")
        .integer("seed", "S", a.seed, {0, 1 << 30}, "seed of the random views")
        .integer("repeats", "N", p.repeats, {1, 100}, "fresh decoders over the same random views")
        .integer("stride", "K", p.stride, {0, 64},
                 "rendered PSNR with the stride-K protocol (2..64), or 0 for none")
        .flag("hardware", p.hardware, "try FFmpeg hardware decoding (falls back to software)")
        .outputFile("json", a.json, "write the rows as a JSON array (fields in docs/cli.md)")
        .outputFile("csv", a.csv, "write the rows as CSV")
        .check([&p] {
            if (p.stride == 1) {
                throw UsageError("--stride expects 2..64, or 0 for no rendering, got '1'");
            }
        });
    addDatasetOptions(command, p.load);
    addBackendOptions(command, p.backend);
    return command;
}

int run(const BenchDecodeArguments& a) {
    DecodeBenchPlan plan = a.plan;
    plan.seed = std::uint32_t(a.seed);
    codec::limitFfmpegLogToErrors();

    const DecodeBenchOutcome outcome =
        runDecodeBenchmark(plan, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
    std::fputs(decodeBenchTable(outcome).c_str(), stdout);
    if (a.json) {
        writeTextFileAtomically(*a.json, decodeBenchJson(outcome));
    }
    if (a.csv) {
        writeTextFileAtomically(*a.csv, decodeBenchCsv(outcome));
    }
    return 0;
}

} // namespace

std::unique_ptr<cli::Subcommand> benchDecodeCommand() {
    return std::make_unique<cli::DeclaredCommand<BenchDecodeArguments>>(declare, run);
}

} // namespace lf::tools
