// lightfield bench decode: the options of the decode benchmark (docs/cli.md) and its outputs.
#include "Codec/CodecNames.hpp"
#include "Codec/FfmpegLog.hpp"
#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Tools/BenchDecode.hpp"
#include "Tools/BenchDecodeReport.hpp"
#include "Tools/Commands.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ValueParsing.hpp"

#include <cstdio>
#include <filesystem>

namespace lf::tools {

namespace {

ArgumentParser benchDecodeParser() {
    ArgumentParser parser(
        "lightfield bench decode", "--dataset PATH [--codec LIST] [--scheme LIST] [options]",
        "Encodes every dataset with every codec, CRF and scheme, then measures the stream size, the\n"
        "median decode time of random views after the centre view is decoded (single-I keeps it as\n"
        "the reference; GOP schemes decode from their GOP's intra frame), the PSNR of every decoded\n"
        "view, and the PSNR of stride-K novel views rendered from decoded inputs (the thesis'\n"
        "Table 2.3 protocol). Lists are comma-separated or repeated options.");
    parser.option("dataset", "PATH", "light field folder; repeatable or a comma list", true)
        .option("codec", "LIST", "vp9, hevc (default both)", true)
        .option("scheme", "LIST",
                "single-i, all-intra, gop-N, one-gop (default single-i,all-intra,gop-30,one-gop)", true)
        .option("crf-vp9", "LIST", "VP9 qualities, 1..63 (default 20,32)", true)
        .option("crf-hevc", "LIST", "HEVC qualities, 1..51 (default 20,28)", true)
        .option("chroma", "420|444", "chroma format (default 420)")
        .option("bit-depth", "8|10", "bits per sample (default 8)")
        .option("random-views", "N", "timed random views per repeat, 1..10000 (default 40)")
        .option("seed", "S", "seed of the random views (default 1)")
        .option("repeats", "N", "fresh decoders over the same random views, 1..100 (default 1)")
        .option("stride", "K", "rendered PSNR with the stride-K protocol, 2..64, or 0 for none (default 4)")
        .flag("hardware", "try FFmpeg hardware decoding (falls back to software)")
        .option("json", "FILE", "write the rows as a JSON array (fields in docs/cli.md)")
        .option("csv", "FILE", "write the rows as CSV");
    addDatasetOptions(parser);
    addBackendOptions(parser);
    return parser;
}

// "a,b" and repeated options alike.
std::vector<std::string> listValues(const ParsedArguments& parsed, const std::string& name) {
    std::vector<std::string> out;
    for (const std::string& value : parsed.values(name)) {
        size_t start = 0;
        while (start <= value.size()) {
            const size_t end = std::min(value.find(',', start), value.size());
            if (end > start) {
                out.push_back(value.substr(start, end - start));
            }
            start = end + 1;
        }
    }
    return out;
}

SchemeChoice parseSchemeChoice(const std::string& text) {
    if (text.rfind("gop-", 0) == 0) {
        return {codec::Scheme::Gop, parseInt("scheme", text.substr(4), 1, 100000)};
    }
    try {
        const codec::Scheme scheme = codec::parseScheme(text);
        if (scheme == codec::Scheme::Gop) {
            throw UsageError("--scheme gop needs its length: gop-N, e.g. gop-30");
        }
        return {scheme, 0};
    } catch (const Error& error) {
        throw UsageError(std::string("--") + error.what() + " or gop-N");
    }
}

std::vector<int> crfList(const ParsedArguments& parsed, const std::string& name, int max,
                         std::vector<int> fallback) {
    const std::vector<std::string> texts = listValues(parsed, name);
    if (texts.empty()) {
        return fallback;
    }
    std::vector<int> values;
    for (const std::string& text : texts) {
        values.push_back(parseInt(name, text, 1, max));
    }
    return values;
}

// Checked before the work, like --json: a benchmark of minutes must not end at an unwritable path.
std::optional<std::string> readOutputPath(const ParsedArguments& parsed, const std::string& name) {
    const auto path = parsed.value(name);
    if (!path) {
        return std::nullopt;
    }
    if (path->empty()) {
        throw UsageError("--" + name + " expects a file name");
    }
    const std::filesystem::path parent = std::filesystem::absolute(*path).parent_path();
    std::error_code error;
    if (!std::filesystem::is_directory(parent, error)) {
        fail("cannot write --", name, " ", *path, ": folder ", parent.string(), " does not exist");
    }
    return path;
}

DecodeBenchPlan readPlan(const ParsedArguments& parsed) {
    DecodeBenchPlan plan;
    plan.datasets = listValues(parsed, "dataset");
    if (plan.datasets.empty()) {
        throw UsageError("'lightfield bench decode' needs --dataset PATH");
    }
    plan.load = readLoadOptions(parsed);
    if (const auto codecs = listValues(parsed, "codec"); !codecs.empty()) {
        plan.codecs.clear();
        for (const std::string& text : codecs) {
            plan.codecs.push_back(codec::VideoCodec(parseChoice("codec", text, "vp9|hevc") + 1));
        }
    }
    if (const auto schemes = listValues(parsed, "scheme"); !schemes.empty()) {
        plan.schemes.clear();
        for (const std::string& text : schemes) {
            plan.schemes.push_back(parseSchemeChoice(text));
        }
    }
    plan.vp9Crfs = crfList(parsed, "crf-vp9", 63, plan.vp9Crfs);
    plan.hevcCrfs = crfList(parsed, "crf-hevc", 51, plan.hevcCrfs);
    if (const auto text = parsed.value("chroma")) {
        plan.chroma = parseChoice("chroma", *text, "420|444") == 0 ? codec::ChromaFormat::Yuv420
                                                                   : codec::ChromaFormat::Yuv444;
    }
    if (const auto text = parsed.value("bit-depth")) {
        plan.bitDepth = parseChoice("bit-depth", *text, "8|10") == 0 ? 8 : 10;
    }
    if (const auto text = parsed.value("random-views")) {
        plan.randomViews = parseInt("random-views", *text, 1, 10000);
    }
    if (const auto text = parsed.value("seed")) {
        plan.seed = uint32_t(parseInt("seed", *text, 0, 1 << 30));
    }
    if (const auto text = parsed.value("repeats")) {
        plan.repeats = parseInt("repeats", *text, 1, 100);
    }
    if (const auto text = parsed.value("stride")) {
        plan.stride = parseInt("stride", *text, 0, 64);
        if (plan.stride == 1) {
            throw UsageError("--stride expects 2..64, or 0 for no rendering, got '1'");
        }
    }
    plan.hardware = parsed.has("hardware");
    plan.backend = readBackendChoice(parsed);
    return plan;
}

void writeText(const std::string& path, const std::string& text) {
    writeFileAtomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

} // namespace

int runBenchDecode(std::span<const std::string> arguments) {
    const ArgumentParser parser = benchDecodeParser();
    const ParsedArguments parsed = parser.parse(arguments);
    if (parsed.helpRequested) {
        std::fputs(parser.help().c_str(), stdout);
        return 0;
    }
    const DecodeBenchPlan plan = readPlan(parsed);
    const auto json = readOutputPath(parsed, "json");
    const auto csv = readOutputPath(parsed, "csv");
    codec::limitFfmpegLogToErrors();

    const DecodeBenchOutcome outcome =
        runDecodeBenchmark(plan, [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
    std::fputs(decodeBenchTable(outcome).c_str(), stdout);
    if (json) {
        writeText(*json, decodeBenchJson(outcome));
    }
    if (csv) {
        writeText(*csv, decodeBenchCsv(outcome));
    }
    return 0;
}

} // namespace lf::tools
