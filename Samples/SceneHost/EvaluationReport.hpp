#pragma once
// What the in-scene evaluation reports (docs/scene-host.md): each path's summary figures by name, goals on
// them (--require psnr_seen_median>=35), the printed table, the JSON file and the PNG plot along the path.
#include "PathEvaluation.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace lf::host {

// A path's summary: (name, value) in a fixed order; NaN where nothing was measured. The names are the JSON
// keys and what --require takes (e.g. psnr_seen_median, psnr_seen_min, gain_over_blend_seen_db,
// seen_off_fraction, temporal_error_mean, ms_per_covered_mpx_spread).
using Summary = std::vector<std::pair<std::string, double>>;
Summary summarise(const PathResult& path);
// The figure `name` of a summary; NaN where it has none.
double summaryValue(const Summary& summary, const std::string& name);

// A path's GPU time as a fixed cost per frame plus a rate per covered pixel, gpu ms = fixedMs + msPerPixel *
// covered px, fitted over the frames with coverage by least squares on the relative error (each frame counts
// alike, whatever its time). NaN unless the covered pixels span at least a factor of 4 (a dolly), where the
// two can be told apart. What "cost follows coverage" leaves over at small coverage (docs/scene-host.md).
struct CostFit {
    double fixedMs;
    double msPerPixel;
};
CostFit fitCost(const PathResult& path);

// A goal on a summary figure, "NAME>=VALUE" or "NAME<=VALUE".
struct Requirement {
    std::string text;
    std::string name;
    bool atLeast = true;
    double value = 0.0;
};
// lf::Error for bad syntax or an unknown name (the message lists the names).
Requirement parseRequirement(const std::string& text);

struct RequirementResult {
    std::string path;
    Requirement requirement;
    double measured = 0.0;
    bool met = false; // NaN never meets a goal
};
std::vector<RequirementResult> checkRequirements(const EvaluationResult& result,
                                                 const std::vector<Requirement>& requirements);

// Per-frame rows and every path's summary.
std::string evaluationTable(const EvaluationResult& result);
void writeEvaluationJson(const std::filesystem::path& file, const EvaluationResult& result,
                         const std::vector<RequirementResult>& requirements);
// PSNR, temporal error, GPU time and time per covered megapixel along the path, one panel each.
void writeEvaluationPlot(const std::filesystem::path& file, const PathResult& path);

} // namespace lf::host
