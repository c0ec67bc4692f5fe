#include "Tools/BenchDecodeReport.hpp"

#include "Codec/CodecNames.hpp"
#include "Tools/ReportFields.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

namespace lf::tools {

namespace {

std::string schemeText(const DecodeBenchRow& row) {
    return codec::schemeLabel(row.scheme.scheme, row.scheme.gopLength);
}

std::string megabytes(size_t bytes) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.2f MB", double(bytes) / 1e6);
    return text;
}

const DecodeBenchRow* findRow(const DecodeBenchOutcome& outcome, const DecodeBenchRow& like,
                              codec::Scheme scheme) {
    for (const DecodeBenchRow& row : outcome.rows) {
        if (row.dataset == like.dataset && row.codec == like.codec && row.crf == like.crf &&
            row.scheme.scheme == scheme) {
            return &row;
        }
    }
    return nullptr;
}

std::string optionalDecibels(double value) {
    return std::isnan(value) ? std::string("-") : decibels(value);
}

} // namespace

double singleISpeedup(const DecodeBenchOutcome& outcome, const DecodeBenchRow& row) {
    const DecodeBenchRow* single = findRow(outcome, row, codec::Scheme::SingleI);
    if (!single || single->randomViewMsMedian <= 0.0) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    return row.randomViewMsMedian / single->randomViewMsMedian;
}

std::string decodeBenchTable(const DecodeBenchOutcome& outcome) {
    std::string out;
    char line[512];
    const DecodeBenchPlan& plan = outcome.plan;
    std::snprintf(
        line, sizeof(line),
        "random views: %d per repeat x %d repeat(s), seed %u, after decoding the centre view; rendered: "
        "stride %d, %s\n",
        plan.randomViews, plan.repeats, plan.seed, plan.stride,
        plan.stride > 0 ? outcome.device.c_str() : "not run");
    out += line;
    for (const DecodeBenchDataset& dataset : outcome.datasets) {
        std::snprintf(line, sizeof(line), "\n%s: %d x %d views of %d x %d px", dataset.name.c_str(),
                      dataset.columns, dataset.rows, dataset.width, dataset.height);
        out += line;
        if (plan.stride > 0) {
            std::snprintf(line, sizeof(line), "; uncompressed stride-%d rendering %s dB", plan.stride,
                          optionalDecibels(dataset.originalRenderedPsnr).c_str());
            out += line;
        }
        out += "\n";
        out += "codec crf scheme     size kB  encode s  first ms  view ms  pkts/view  decoded dB  min dB  "
               "rendered dB  "
               "x single-i\n";
        for (const DecodeBenchRow& row : outcome.rows) {
            if (row.dataset != dataset.name) {
                continue;
            }
            std::snprintf(
                line, sizeof(line), "%-5s %3d %-9s %9.1f %9.1f %9.2f %8.3f %10.2f %11s %7s %12s %10.2f\n",
                codec::codecName(row.codec), row.crf, schemeText(row).c_str(), double(row.sizeBytes) / 1000.0,
                row.encodeSeconds, row.referenceMs, row.randomViewMsMedian, row.packetsPerRandomView,
                decibels(row.decodedPsnr).c_str(), decibels(row.decodedPsnrMin).c_str(),
                optionalDecibels(row.renderedPsnr).c_str(), singleISpeedup(outcome, row));
            out += line;
        }
        // Memory for playback: the decoder keeps the reference; views in flight and the cache hold RGBA.
        for (const codec::VideoCodec videoCodec : plan.codecs) {
            for (const DecodeBenchRow& row : outcome.rows) {
                if (row.dataset != dataset.name || row.codec != videoCodec ||
                    row.scheme.scheme != codec::Scheme::SingleI) {
                    continue;
                }
                std::snprintf(
                    line, sizeof(line),
                    "memory (%s): one view %s as RGBA8, %s as decoded planes; single-I reference kept %s; "
                    "every view decoded %s\n",
                    codec::codecName(row.codec), megabytes(dataset.viewRgbaBytes).c_str(),
                    megabytes(row.viewYuvBytes).c_str(), megabytes(row.referenceBytes).c_str(),
                    megabytes(dataset.allViewsRgbaBytes).c_str());
                out += line;
                break;
            }
        }
    }
    return out;
}

std::string decodeBenchJson(const DecodeBenchOutcome& outcome) {
    nlohmann::json rows = nlohmann::json::array();
    for (const DecodeBenchRow& row : outcome.rows) {
        const DecodeBenchDataset* dataset = nullptr;
        for (const DecodeBenchDataset& d : outcome.datasets) {
            dataset = d.name == row.dataset ? &d : dataset;
        }
        rows.push_back({
            {"dataset", row.dataset},
            {"codec", codec::codecName(row.codec)},
            {"scheme", schemeText(row)},
            {"gop_length", row.scheme.gopLength},
            {"crf", row.crf},
            {"chroma", codec::chromaName(outcome.plan.chroma)},
            {"bit_depth", outcome.plan.bitDepth},
            {"size_bytes", row.sizeBytes},
            {"encode_s", row.encodeSeconds},
            {"first_decode_ms", row.referenceMs},
            {"random_view_ms_median", row.randomViewMsMedian},
            {"random_view_ms_mean", row.randomViewMsMean},
            {"random_views", outcome.plan.randomViews * outcome.plan.repeats},
            {"packets_per_random_view", row.packetsPerRandomView},
            {"slower_than_single_i", finiteOrNull(singleISpeedup(outcome, row))},
            {"decoded_psnr", finiteOrNull(row.decodedPsnr)},
            {"decoded_psnr_min", finiteOrNull(row.decodedPsnrMin)},
            {"rendered_psnr", finiteOrNull(row.renderedPsnr)},
            {"rendered_stride", outcome.plan.stride},
            {"original_rendered_psnr", finiteOrNull(dataset ? dataset->originalRenderedPsnr : NAN)},
            {"view_yuv_bytes", row.viewYuvBytes},
            {"view_rgba_bytes", dataset ? dataset->viewRgbaBytes : 0},
            {"reference_bytes", row.referenceBytes},
            {"all_views_rgba_bytes", dataset ? dataset->allViewsRgbaBytes : 0},
            {"hardware_decode", row.hardware},
            {"render_device", outcome.device},
        });
    }
    return rows.dump(2) + "\n";
}

std::string decodeBenchCsv(const DecodeBenchOutcome& outcome) {
    std::string out =
        "dataset,codec,scheme,crf,size_bytes,encode_s,first_decode_ms,random_view_ms_median,"
        "random_view_ms_mean,packets_per_random_view,slower_than_single_i,decoded_psnr,decoded_psnr_min,"
        "rendered_psnr,view_yuv_bytes,reference_bytes\n";
    auto number = [](double value) {
        char text[32];
        std::snprintf(text, sizeof(text), "%.6g", value);
        return std::isfinite(value) ? std::string(text) : std::string();
    };
    for (const DecodeBenchRow& row : outcome.rows) {
        out += row.dataset + "," + codec::codecName(row.codec) + "," + schemeText(row) + "," +
               std::to_string(row.crf) + "," + std::to_string(row.sizeBytes) + "," +
               number(row.encodeSeconds) + "," + number(row.referenceMs) + "," +
               number(row.randomViewMsMedian) + "," + number(row.randomViewMsMean) + "," +
               number(row.packetsPerRandomView) + "," + number(singleISpeedup(outcome, row)) + "," +
               number(row.decodedPsnr) + "," + number(row.decodedPsnrMin) + "," + number(row.renderedPsnr) +
               "," + std::to_string(row.viewYuvBytes) + "," + std::to_string(row.referenceBytes) + "\n";
    }
    return out;
}

} // namespace lf::tools
