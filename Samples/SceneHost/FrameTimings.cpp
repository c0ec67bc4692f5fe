#include "FrameTimings.hpp"

#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace lf::host {
namespace {

struct Summary {
    double mean = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
};

Summary summarise(std::vector<double> values) {
    Summary s;
    if (values.empty())
        return s;
    s.mean = std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
    s.max = *std::max_element(values.begin(), values.end());
    s.median = median(values);
    std::sort(values.begin(), values.end());
    s.p95 = values[std::min(values.size() - 1, std::size_t(double(values.size()) * 0.95))];
    return s;
}

} // namespace

FrameTimings::FrameTimings(std::vector<StageSpec> stages)
    : stages_(std::move(stages)), current_(stages_.size(), 0.0) {}

void FrameTimings::add(std::size_t stage, double milliseconds) {
    current_[stage] += milliseconds;
}

void FrameTimings::endFrame() {
    rows_.push_back(current_);
    std::fill(current_.begin(), current_.end(), 0.0);
}

std::string FrameTimings::table() const {
    std::string out;
    char line[160];
    std::snprintf(line, sizeof(line), "%-18s %10s %10s %10s %10s\n", "stage (ms)", "mean", "median", "p95",
                  "max");
    out += line;
    std::vector<double> totals(rows_.size(), 0.0);
    for (std::size_t s = 0; s < stages_.size(); ++s) {
        std::vector<double> values;
        for (std::size_t f = 0; f < rows_.size(); ++f) {
            values.push_back(rows_[f][s]);
            if (stages_[s].inFrameTotal)
                totals[f] += rows_[f][s];
        }
        const Summary summary = summarise(values);
        std::snprintf(line, sizeof(line), "%-18s %10.2f %10.2f %10.2f %10.2f\n", stages_[s].name.c_str(),
                      summary.mean, summary.median, summary.p95, summary.max);
        out += line;
    }
    const Summary total = summarise(totals);
    std::snprintf(line, sizeof(line), "%-18s %10.2f %10.2f %10.2f %10.2f\n", "frame", total.mean,
                  total.median, total.p95, total.max);
    out += line;
    return out;
}

void FrameTimings::writeJson(const std::filesystem::path& file) const {
    nlohmann::json stages = nlohmann::json::object();
    for (std::size_t s = 0; s < stages_.size(); ++s) {
        std::vector<double> values;
        for (const auto& row : rows_)
            values.push_back(row[s]);
        const Summary summary = summarise(values);
        stages[stages_[s].name] = {{"mean_ms", summary.mean},
                                   {"median_ms", summary.median},
                                   {"p95_ms", summary.p95},
                                   {"max_ms", summary.max},
                                   {"per_frame_ms", values}};
    }
    const std::string text = nlohmann::json{{"frames", rows_.size()}, {"stages", stages}}.dump(2) + "\n";
    writeTextFileAtomically(file, text);
}

} // namespace lf::host
