#include "EvaluationReport.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"
#include "Core/Metrics.hpp"
#include "Core/PlotLines.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

namespace lf::host {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

std::vector<double> finiteValues(const PathResult& path,
                                 const std::function<double(const FrameMetrics&)>& get) {
    std::vector<double> values;
    for (const FrameMetrics& frame : path.frames) {
        const double v = get(frame);
        if (!std::isnan(v))
            values.push_back(v);
    }
    return values;
}

double meanOf(const std::vector<double>& values) {
    if (values.empty())
        return kNone;
    double sum = 0.0;
    for (const double v : values)
        sum += v;
    return sum / double(values.size());
}

double minOf(const std::vector<double>& values) {
    return values.empty() ? kNone : *std::min_element(values.begin(), values.end());
}

double maxOf(const std::vector<double>& values) {
    return values.empty() ? kNone : *std::max_element(values.begin(), values.end());
}

double medianOf(const std::vector<double>& values) {
    return values.empty() ? kNone : median(values);
}

// The mean over frames of a - b, over the frames where both were measured.
double meanDifference(const PathResult& path, double FrameMetrics::*a, double FrameMetrics::*b) {
    std::vector<double> differences;
    for (const FrameMetrics& frame : path.frames)
        if (!std::isnan(frame.*a) && !std::isnan(frame.*b))
            differences.push_back(frame.*a - frame.*b);
    return meanOf(differences);
}

// The largest relative distance of a value from the median: |x / median - 1|.
double spreadAroundMedian(const std::vector<double>& values) {
    const double middle = medianOf(values);
    if (std::isnan(middle) || middle <= 0.0)
        return kNone;
    double spread = 0.0;
    for (const double v : values)
        spread = std::max(spread, std::abs(v / middle - 1.0));
    return spread;
}

const std::vector<std::string>& summaryNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const auto& [name, value] : summarise(PathResult{}))
            out.push_back(name);
        return out;
    }();
    return names;
}

// The node's passes as the pass timestamps name them (FrameMetrics::passes), in the order they run.
struct PassField {
    const char* name;
    double node::PassTimes::*ms;
};
constexpr PassField kPassFields[] = {
    {"upload", &node::PassTimes::uploadMs},       {"focus", &node::PassTimes::focusMs},
    {"coarse", &node::PassTimes::coarseMs},       {"prior", &node::PassTimes::priorMs},
    {"fallback", &node::PassTimes::fallbackMs},   {"filter", &node::PassTimes::filterMs},
    {"composite", &node::PassTimes::compositeMs},
};

bool hasPassTimes(const PathResult& path) {
    return std::any_of(path.frames.begin(), path.frames.end(),
                       [](const FrameMetrics& f) { return f.passes.has_value(); });
}

std::string number(double value, const char* format = "%.2f") {
    if (std::isnan(value))
        return "-";
    char text[32];
    std::snprintf(text, sizeof(text), format, value);
    return text;
}

double passMedian(const PathResult& path, double node::PassTimes::*ms) {
    return medianOf(
        finiteValues(path, [ms](const FrameMetrics& f) { return f.passes ? *f.passes.*ms : kNone; }));
}

// " text", right-aligned in a column of the passes' width.
std::string column(const std::string& text) {
    char cell[32];
    std::snprintf(cell, sizeof(cell), " %9s", text.c_str());
    return cell;
}

} // namespace

double summaryValue(const Summary& summary, const std::string& name) {
    for (const auto& [key, value] : summary)
        if (key == name)
            return value;
    return kNone;
}

CostFit fitCost(const PathResult& path) {
    // Weighted least squares, weights 1 / t^2: minimises the sum of ((a + b n - t) / t)^2.
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, t0 = 0.0, t1 = 0.0;
    double least = std::numeric_limits<double>::infinity(), most = 0.0;
    int frames = 0;
    for (const FrameMetrics& frame : path.frames) {
        if (frame.covered == 0 || !(frame.gpuMs > 0.0) || !std::isfinite(frame.gpuMs))
            continue;
        const double n = double(frame.covered);
        const double w = 1.0 / (frame.gpuMs * frame.gpuMs);
        s0 += w;
        s1 += w * n;
        s2 += w * n * n;
        t0 += w * frame.gpuMs;
        t1 += w * n * frame.gpuMs;
        least = std::min(least, n);
        most = std::max(most, n);
        ++frames;
    }
    const double determinant = s0 * s2 - s1 * s1;
    if (frames < 3 || most < 4.0 * least || !(determinant > 0.0))
        return {kNone, kNone};
    return {(t0 * s2 - t1 * s1) / determinant, (s0 * t1 - s1 * t0) / determinant};
}

Summary summarise(const PathResult& path) {
    const auto values = [&](double FrameMetrics::*field) {
        return finiteValues(path, [field](const FrameMetrics& f) { return f.*field; });
    };
    const auto psnrSeen = values(&FrameMetrics::psnrSeen);
    const auto psnrCovered = values(&FrameMetrics::psnrCovered);
    const auto blendSeen = values(&FrameMetrics::blendPsnrSeen);
    const auto blendCovered = values(&FrameMetrics::blendPsnrCovered);
    const auto msPerMpx = finiteValues(path, [](const FrameMetrics& f) { return f.msPerCoveredMegapixel(); });
    const auto offFraction = finiteValues(
        path, [](const FrameMetrics& f) { return f.seen ? double(f.seenOff) / double(f.seen) : kNone; });
    const auto uncoveredMs =
        finiteValues(path, [](const FrameMetrics& f) { return f.covered ? kNone : f.gpuMs; });
    const CostFit cost = fitCost(path);
    std::size_t seen = 0, off = 0;
    for (const FrameMetrics& frame : path.frames) {
        seen += frame.seen;
        off += frame.seenOff;
    }
    return {
        {"frames", double(path.frames.size())},
        {"coverage_mean", meanOf(finiteValues(path, [](const FrameMetrics& f) { return f.coverage(); }))},
        {"seen_of_covered_mean", meanOf(finiteValues(path,
                                                     [](const FrameMetrics& f) {
                                                         return f.covered ? double(f.seen) / double(f.covered)
                                                                          : kNone;
                                                     }))},
        {"psnr_seen_median", medianOf(psnrSeen)},
        {"psnr_seen_min", minOf(psnrSeen)},
        {"psnr_seen_mean", meanOf(psnrSeen)},
        {"ssim_seen_mean", meanOf(values(&FrameMetrics::ssimSeen))},
        {"blend_psnr_seen_mean", meanOf(blendSeen)},
        {"gain_over_blend_seen_db",
         meanDifference(path, &FrameMetrics::psnrSeen, &FrameMetrics::blendPsnrSeen)},
        {"psnr_covered_median", medianOf(psnrCovered)},
        {"psnr_covered_min", minOf(psnrCovered)},
        {"psnr_covered_mean", meanOf(psnrCovered)},
        {"ssim_covered_mean", meanOf(values(&FrameMetrics::ssimCovered))},
        {"blend_psnr_covered_mean", meanOf(blendCovered)},
        {"gain_over_blend_covered_db",
         meanDifference(path, &FrameMetrics::psnrCovered, &FrameMetrics::blendPsnrCovered)},
        {"seen_off_fraction", seen ? double(off) / double(seen) : kNone},
        {"seen_off_fraction_max", maxOf(offFraction)},
        {"temporal_error_mean", meanOf(values(&FrameMetrics::temporal))},
        {"temporal_error_seen_mean", meanOf(values(&FrameMetrics::temporalSeen))},
        {"blend_temporal_error_mean", meanOf(values(&FrameMetrics::blendTemporal))},
        {"gpu_ms_median", medianOf(values(&FrameMetrics::gpuMs))},
        {"ms_per_covered_mpx_median", medianOf(msPerMpx)},
        {"ms_per_covered_mpx_spread", spreadAroundMedian(msPerMpx)},
        {"gpu_ms_fixed", cost.fixedMs},
        {"gpu_us_per_covered_px", 1000.0 * cost.msPerPixel},
        // What an instance costs where it covers nothing (issue 11 must-show 4: <= 0.3 ms).
        {"uncovered_frames", double(uncoveredMs.size())},
        {"gpu_ms_uncovered_median", medianOf(uncoveredMs)},
        {"gpu_ms_uncovered_max", maxOf(uncoveredMs)},
        // The node's passes (--pass-times; NaN without), medians over the frames.
        {"pass_upload_ms_median", passMedian(path, &node::PassTimes::uploadMs)},
        {"pass_focus_ms_median", passMedian(path, &node::PassTimes::focusMs)},
        {"pass_prior_ms_median", passMedian(path, &node::PassTimes::priorMs)},
        {"pass_fallback_ms_median", passMedian(path, &node::PassTimes::fallbackMs)},
        {"pass_filter_ms_median", passMedian(path, &node::PassTimes::filterMs)},
        {"pass_composite_ms_median", passMedian(path, &node::PassTimes::compositeMs)},
    };
}

Requirement parseRequirement(const std::string& text) {
    Requirement requirement;
    requirement.text = text;
    std::size_t at = text.find(">=");
    requirement.atLeast = at != std::string::npos;
    if (at == std::string::npos)
        at = text.find("<=");
    if (at == std::string::npos || at == 0)
        fail(Errc::InvalidArgument, "requirement '", text, "': expected NAME>=VALUE or NAME<=VALUE");
    requirement.name = text.substr(0, at);
    const std::string value = text.substr(at + 2);
    try {
        std::size_t used = 0;
        requirement.value = std::stod(value, &used);
        if (used != value.size() || !std::isfinite(requirement.value))
            throw std::invalid_argument(value);
    } catch (const std::exception&) {
        fail(Errc::InvalidArgument, "requirement '", text, "': '", value, "' is not a number");
    }
    const auto& names = summaryNames();
    if (std::find(names.begin(), names.end(), requirement.name) == names.end()) {
        std::string list;
        for (const std::string& name : names)
            list += (list.empty() ? "" : ", ") + name;
        fail(Errc::InvalidArgument, "requirement '", text, "': no figure named '", requirement.name,
             "' (figures: ", list, ")");
    }
    return requirement;
}

std::vector<RequirementResult> checkRequirements(const EvaluationResult& result,
                                                 const std::vector<Requirement>& requirements) {
    std::vector<RequirementResult> out;
    for (const PathResult& path : result.paths) {
        const Summary summary = summarise(path);
        for (const Requirement& requirement : requirements) {
            RequirementResult r{path.name, requirement, summaryValue(summary, requirement.name), false};
            r.met = requirement.atLeast ? r.measured >= requirement.value : r.measured <= requirement.value;
            out.push_back(r);
        }
    }
    return out;
}

std::string evaluationTable(const EvaluationResult& result) {
    std::string out;
    char line[256];
    for (const PathResult& path : result.paths) {
        std::snprintf(line, sizeof(line), "\npath %s: %zu frames at %.4g fps\n", path.name.c_str(),
                      path.frames.size(), double(path.fps));
        out += line;
        std::snprintf(line, sizeof(line), "%5s %7s %6s %6s %8s %8s %8s %8s %6s %6s %8s %8s %9s\n", "frame",
                      "time", "cov%", "seen%", "PSNRseen", "blend", "PSNRcov", "blend", "SSIMs", "off%",
                      "temporal", "gpu ms", "ms/Mpx");
        out += line;
        if (hasPassTimes(path)) { // the passes' columns go on the same lines, after the frame's
            out.pop_back();
            for (const PassField& field : kPassFields)
                out += column(field.name);
            out += "\n";
        }
        for (const FrameMetrics& f : path.frames) {
            std::snprintf(line, sizeof(line), "%5d %7.3f %6.2f %6.2f %8s %8s %8s %8s %6s %6s %8s %8s %9s\n",
                          f.index, double(f.time), 100.0 * f.coverage(),
                          f.covered ? 100.0 * double(f.seen) / double(f.covered) : 0.0,
                          number(f.psnrSeen).c_str(), number(f.blendPsnrSeen).c_str(),
                          number(f.psnrCovered).c_str(), number(f.blendPsnrCovered).c_str(),
                          number(f.ssimSeen, "%.3f").c_str(),
                          number(f.seen ? 100.0 * double(f.seenOff) / double(f.seen) : kNone).c_str(),
                          number(f.temporal, "%.4f").c_str(), number(f.gpuMs, "%.1f").c_str(),
                          number(f.msPerCoveredMegapixel(), "%.0f").c_str());
            out += line;
            if (f.passes) {
                out.pop_back();
                for (const PassField& field : kPassFields)
                    out += column(number(*f.passes.*field.ms, "%.1f"));
                out += "\n";
            }
        }
    }
    out += "\nsummary (seen: pixels some grid view saw; covered: every pixel a proxy covers)\n";
    std::snprintf(line, sizeof(line), "%-12s %6s %8s %8s %8s %8s %8s %8s %8s %8s %9s %8s %9s %8s %8s\n",
                  "path", "frames", "seen med", "seen min", "seen avg", "blend", "gain dB", "cov med", "off%",
                  "temporal", "ms/Mpx", "spread", "idle ms", "fixed ms", "us/px");
    out += line;
    for (const PathResult& path : result.paths) {
        const Summary s = summarise(path);
        const auto get = [&](const char* name) {
            return summaryValue(s, name);
        };
        std::snprintf(
            line, sizeof(line), "%-12s %6zu %8s %8s %8s %8s %8s %8s %8s %8s %9s %8s %9s %8s %8s\n",
            path.name.c_str(), path.frames.size(), number(get("psnr_seen_median")).c_str(),
            number(get("psnr_seen_min")).c_str(), number(get("psnr_seen_mean")).c_str(),
            number(get("blend_psnr_seen_mean")).c_str(), number(get("gain_over_blend_seen_db")).c_str(),
            number(get("psnr_covered_median")).c_str(), number(100.0 * get("seen_off_fraction")).c_str(),
            number(get("temporal_error_mean"), "%.4f").c_str(),
            number(get("ms_per_covered_mpx_median"), "%.0f").c_str(),
            number(get("ms_per_covered_mpx_spread"), "%.2f").c_str(),
            number(get("gpu_ms_uncovered_max"), "%.3f").c_str(), number(get("gpu_ms_fixed")).c_str(),
            number(get("gpu_us_per_covered_px")).c_str());
        out += line;
    }
    return out;
}

namespace {

nlohmann::json passJson(const std::optional<node::PassTimes>& passes) {
    if (!passes)
        return nullptr;
    nlohmann::json out = nlohmann::json::object();
    for (const PassField& field : kPassFields)
        out[field.name] = *passes.*field.ms;
    out["items"] = passes->items;
    return out;
}

} // namespace

void writeEvaluationJson(const std::filesystem::path& file, const EvaluationResult& result,
                         const std::vector<RequirementResult>& requirements) {
    using nlohmann::json;
    json paths = json::array();
    for (const PathResult& path : result.paths) {
        json frames = json::array();
        for (const FrameMetrics& f : path.frames)
            frames.push_back({{"index", f.index},
                              {"time", f.time},
                              {"camera_position", {f.position.x, f.position.y, f.position.z}},
                              {"pixels", f.pixels},
                              {"covered_pixels", f.covered},
                              {"seen_pixels", f.seen},
                              {"coverage", f.coverage()},
                              {"psnr_covered_db", f.psnrCovered},
                              {"ssim_covered", f.ssimCovered},
                              {"psnr_seen_db", f.psnrSeen},
                              {"ssim_seen", f.ssimSeen},
                              {"blend_psnr_covered_db", f.blendPsnrCovered},
                              {"blend_ssim_covered", f.blendSsimCovered},
                              {"blend_psnr_seen_db", f.blendPsnrSeen},
                              {"blend_ssim_seen", f.blendSsimSeen},
                              {"seen_off_pixels", f.seenOff},
                              {"temporal_error", f.temporal},
                              {"temporal_error_seen", f.temporalSeen},
                              {"blend_temporal_error", f.blendTemporal},
                              {"gpu_ms", f.gpuMs},
                              {"blend_gpu_ms", f.blendGpuMs},
                              {"ms_per_covered_mpx", f.msPerCoveredMegapixel()},
                              {"pass_ms", passJson(f.passes)}});
        json summary = json::object();
        for (const auto& [name, value] : summarise(path))
            summary[name] = value;
        paths.push_back({{"name", path.name}, {"fps", path.fps}, {"summary", summary}, {"frames", frames}});
    }
    json goals = json::array();
    bool allMet = true;
    for (const RequirementResult& r : requirements) {
        goals.push_back({{"path", r.path},
                         {"requirement", r.requirement.text},
                         {"measured", r.measured},
                         {"met", r.met}});
        allMet = allMet && r.met;
    }
    const json root = {{"scene", result.scene},
                       {"device", result.device},
                       {"light_fields", result.lightFields},
                       {"size", {result.width, result.height}},
                       {"supersample", result.supersample},
                       {"seen_decided", result.seenDecided},
                       {"blend_focus_px", result.blendFocus},
                       {"off_threshold", 0.1},
                       {"paths", paths},
                       {"requirements", goals},
                       {"all_met", allMet}};
    const std::string text = root.dump(2) + "\n";
    writeTextFileAtomically(file, text);
}

void writeEvaluationPlot(const std::filesystem::path& file, const PathResult& path) {
    std::vector<double> x;
    const auto series = [&](double (*get)(const FrameMetrics&)) {
        std::vector<double> y;
        for (const FrameMetrics& f : path.frames)
            y.push_back(get(f));
        return y;
    };
    for (const FrameMetrics& f : path.frames)
        x.push_back(f.index);
    constexpr PlotColour kNode{40, 90, 200}, kBlend{220, 120, 30}, kCovered{120, 170, 230};
    const std::string xLabel = "frame (" + number(path.fps, "%.4g") + " fps)";
    const LinePanel panels[] = {
        {"PSNR along '" + path.name + "'",
         xLabel,
         "dB",
         x,
         {{"node, seen", kNode, series([](const FrameMetrics& f) { return f.psnrSeen; })},
          {"node, covered", kCovered, series([](const FrameMetrics& f) { return f.psnrCovered; })},
          {"blend, seen", kBlend, series([](const FrameMetrics& f) { return f.blendPsnrSeen; })}}},
        {"temporal error (covered in both frames)",
         xLabel,
         "mean abs",
         x,
         {{"node", kNode, series([](const FrameMetrics& f) { return f.temporal; })},
          {"blend", kBlend, series([](const FrameMetrics& f) { return f.blendTemporal; })}}},
        {"GPU time of the node", xLabel, "ms", x, {{"node", kNode, series([](const FrameMetrics& f) {
                                                        return f.gpuMs;
                                                    })}}},
        {"GPU time per covered megapixel",
         xLabel,
         "ms/Mpx",
         x,
         {{"node", kNode, series([](const FrameMetrics& f) { return f.msPerCoveredMegapixel(); })}}},
    };
    writePng(file, renderLinePanels(panels, 960, 260));
}

} // namespace lf::host
