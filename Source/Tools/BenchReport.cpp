#include "Tools/BenchReport.hpp"

#include "Core/Metrics.hpp"
#include "Core/PlotScatter.hpp"
#include "Tools/ReportFields.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace lf::tools {

namespace {

std::string format(const char* pattern, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), pattern, value);
    return buffer;
}

// The dataset's folder name: what a reader recognises in a table or a plot title.
std::string datasetName(const std::string& folder) {
    const std::filesystem::path path(folder);
    const std::string name = path.filename().string();
    return name.empty() ? path.parent_path().filename().string() : name;
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) {
        return text;
    }
    std::string quoted = "\"";
    for (const char c : text) {
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return quoted + "\"";
}

// The 1-minute load averages logged with a row's rounds: "load 3.1-5.4 (median 4.2)".
std::string loadText(const std::vector<double>& samples) {
    std::vector<double> known;
    for (const double load : samples) {
        if (std::isfinite(load)) {
            known.push_back(load);
        }
    }
    if (known.empty()) {
        return "load not known";
    }
    const auto [low, high] = std::minmax_element(known.begin(), known.end());
    char text[96];
    std::snprintf(text, sizeof(text), "load %.1f-%.1f (median %.1f)", *low, *high, median(known));
    return text;
}

nlohmann::json loadsJson(const std::vector<double>& samples) {
    nlohmann::json loads = nlohmann::json::array();
    for (const double load : samples) {
        loads.push_back(finiteOrNull(load));
    }
    return loads;
}

double interquartilePct(double median, double q1, double q3) {
    return median > 0.0 ? (q3 - q1) / median * 100.0 : 0.0;
}

// "g" on the GPU-time front, "c" on the CPU-time front; "*" first when on the front that decides.
std::string frontMarks(const BenchRow& row) {
    std::string marks = row.onParetoFront ? "*" : "";
    marks += row.onGpuFront ? "g" : "";
    marks += row.onCpuFront ? "c" : "";
    return marks;
}

const char* costName(CostMeasure cost) {
    return cost == CostMeasure::CpuTime ? "cpu ms" : "gpu ms";
}

} // namespace

std::string benchTable(const BenchOutcome& outcome) {
    std::string out = "focus benchmark on " + outcome.deviceName + "\n";
    std::string group;
    for (const BenchRow& row : outcome.rows) {
        const std::string heading = datasetName(row.dataset) + ", stride " + std::to_string(row.stride) +
                                    " (" + std::to_string(row.targets) + " targets)";
        if (heading != group) {
            group = heading;
            char line[240];
            std::snprintf(line, sizeof(line),
                          "\n%s, %zu rounds, %s\n  %-16s %9s %8s %10s %6s %8s %8s %10s %6s %8s %8s %6s\n",
                          heading.c_str(), row.gpuMsSamples.size(), loadText(row.loadSamples).c_str(),
                          "config", "psnr dB", "ssim", "gpu ms", "iqr %", "speedup", "paired", "cpu ms",
                          "iqr %", "paired", "psnr %", "front");
            out += line;
        }
        char line[240];
        std::snprintf(line, sizeof(line),
                      "  %-16s %9s %8.4f %10.3f %6.1f %7.2fx %7.2fx %10.3f %6.1f %7.2fx %+8.2f %6s\n",
                      row.config.c_str(), decibels(row.meanPsnr).c_str(), row.meanSsim, row.gpuMsMedian,
                      interquartilePct(row.gpuMsMedian, row.gpuMsQ1, row.gpuMsQ3), row.speedupVsBaseline,
                      row.pairedSpeedupVsBaseline, row.cpuMsMedian,
                      interquartilePct(row.cpuMsMedian, row.cpuMsQ1, row.cpuMsQ3),
                      row.pairedCpuSpeedupVsBaseline, row.psnrChangeVsBaselinePct, frontMarks(row).c_str());
        out += line;
        if (row.fromMap) {
            const MapRenderCost& c = *row.fromMap;
            out += "  rendering from the '" + c.config + "' focus map: synthesis " +
                   format("%.3f", c.synthesisMs) + " ms, " + std::to_string(c.fetchesPerPixel) +
                   " fetches/px; single-texture copy " + format("%.3f", c.copyMs) + " ms, " +
                   std::to_string(c.copyFetchesPerPixel) + " fetch/px; ratio " +
                   format("%.2f", c.copyMs > 0.0 ? c.synthesisMs / c.copyMs : 0.0) + "\n";
        }
    }
    out +=
        "\ngpu ms (timestamp queries) and cpu ms (the process' CPU time, every thread) are medians over the\n"
        "rounds, iqr % the interquartile range over each; speedup (of medians), paired (median over rounds\n"
        "of the ratio within a round) and psnr % are against '" +
        outcome.baseline +
        "' in the same group; front: g / c on the Pareto front of psnr vs gpu ms / cpu ms,\n"
        "* on the one that decides here (" +
        costName(outcome.frontCost) + ")\n";
    return out;
}

std::string benchJson(const BenchOutcome& outcome) {
    nlohmann::json rows = nlohmann::json::array();
    for (const BenchRow& row : outcome.rows) {
        nlohmann::json json = {
            {"config", row.config},
            {"spec", row.spec},
            {"dataset", row.dataset},
            {"stride", row.stride},
            {"targets", row.targets},
            {"mean_psnr", finiteOrNull(row.meanPsnr)},
            {"mean_ssim", row.meanSsim},
            {"gpu_ms_median", row.gpuMsMedian},
            {"gpu_ms_q1", row.gpuMsQ1},
            {"gpu_ms_q3", row.gpuMsQ3},
            {"gpu_ms_samples", row.gpuMsSamples},
            {"load_samples", loadsJson(row.loadSamples)},
            {"cpu_ms_median", row.cpuMsMedian},
            {"cpu_ms_q1", row.cpuMsQ1},
            {"cpu_ms_q3", row.cpuMsQ3},
            {"cpu_ms_samples", row.cpuMsSamples},
            {"paired_cpu_speedup_vs_baseline", row.pairedCpuSpeedupVsBaseline},
            {"speedup_vs_baseline", row.speedupVsBaseline},
            {"paired_speedup_vs_baseline", row.pairedSpeedupVsBaseline},
            {"psnr_change_vs_baseline_pct", finiteOrNull(row.psnrChangeVsBaselinePct)},
            {"pareto_front", row.onParetoFront},
            {"pareto_front_gpu", row.onGpuFront},
            {"pareto_front_cpu", row.onCpuFront},
            {"pareto_front_cost", costName(outcome.frontCost)},
            {"device", outcome.deviceName},
        };
        if (row.fromMap) {
            const MapRenderCost& c = *row.fromMap;
            json["render_from_map"] = {{"synthesis_ms", c.synthesisMs},
                                       {"copy_ms", c.copyMs},
                                       {"synthesis_vs_copy", c.copyMs > 0.0 ? c.synthesisMs / c.copyMs : 0.0},
                                       {"fetches_per_pixel", c.fetchesPerPixel},
                                       {"copy_fetches_per_pixel", c.copyFetchesPerPixel}};
        }
        rows.push_back(std::move(json));
    }
    return rows.dump(2) + "\n";
}

std::string benchCsv(const BenchOutcome& outcome) {
    std::string out =
        "config,spec,dataset,stride,targets,mean_psnr,mean_ssim,gpu_ms_median,speedup_vs_baseline,"
        "psnr_change_vs_baseline_pct,pareto_front,device,gpu_ms_q1,gpu_ms_q3,paired_speedup_vs_baseline,"
        "rounds,cpu_ms_median,cpu_ms_q1,cpu_ms_q3,paired_cpu_speedup_vs_baseline,pareto_front_gpu,"
        "pareto_front_cpu\n";
    for (const BenchRow& row : outcome.rows) {
        out += csvField(row.config) + "," + csvField(row.spec) + "," + csvField(row.dataset) + "," +
               std::to_string(row.stride) + "," + std::to_string(row.targets) + "," +
               format("%.4f", row.meanPsnr) + "," + format("%.5f", row.meanSsim) + "," +
               format("%.4f", row.gpuMsMedian) + "," + format("%.4f", row.speedupVsBaseline) + "," +
               format("%.3f", row.psnrChangeVsBaselinePct) + "," + (row.onParetoFront ? "1" : "0") + "," +
               csvField(outcome.deviceName) + "," + format("%.4f", row.gpuMsQ1) + "," +
               format("%.4f", row.gpuMsQ3) + "," + format("%.4f", row.pairedSpeedupVsBaseline) + "," +
               std::to_string(row.gpuMsSamples.size()) + "," + format("%.4f", row.cpuMsMedian) + "," +
               format("%.4f", row.cpuMsQ1) + "," + format("%.4f", row.cpuMsQ3) + "," +
               format("%.4f", row.pairedCpuSpeedupVsBaseline) + "," + (row.onGpuFront ? "1" : "0") + "," +
               (row.onCpuFront ? "1" : "0") + "\n";
    }
    return out;
}

ImageRGBA8 benchPlot(const BenchOutcome& outcome) {
    std::vector<ScatterPanel> panels;
    std::map<std::pair<std::string, int>, std::size_t> index;
    for (const BenchRow& row : outcome.rows) {
        const auto key = std::make_pair(row.dataset, row.stride);
        if (!index.count(key)) {
            index[key] = panels.size();
            ScatterPanel panel;
            panel.title = datasetName(row.dataset) + ", stride " + std::to_string(row.stride);
            panel.xLabel = outcome.frontCost == CostMeasure::CpuTime
                               ? "process CPU ms per render (median), " + outcome.deviceName
                               : "GPU ms per render (median), " + outcome.deviceName;
            panel.yLabel = "mean PSNR dB";
            panels.push_back(panel);
        }
        const double cost = outcome.frontCost == CostMeasure::CpuTime ? row.cpuMsMedian : row.gpuMsMedian;
        panels[index[key]].points.push_back({cost, row.meanPsnr, row.config, row.onParetoFront});
    }
    return renderScatterPanels(panels);
}

} // namespace lf::tools
