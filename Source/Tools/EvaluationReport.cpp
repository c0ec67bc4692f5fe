#include "Tools/EvaluationReport.hpp"

#include "Render/FocusOptionNames.hpp"
#include "Tools/CommonOptions.hpp"
#include "Tools/ReportFields.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace lf::tools {

std::string evaluationTable(const EvaluationResult& result, const EvaluationContext& context) {
    std::ostringstream out;
    char line[160];
    std::snprintf(line, sizeof(line), "%s, stride %d (%d x %d inputs), method %s, backend %s: %s\n",
                  context.dataset.c_str(), result.stride, result.inputColumns, result.inputRows,
                  std::string(optionName(context.settings.method)).c_str(), backendName(context.backend),
                  context.deviceName.c_str());
    out << line;
    out << "  target     psnr dB     ssim   total ms\n";
    for (const TargetResult& t : result.targets) {
        std::snprintf(line, sizeof(line), "  %3d,%-3d %10s %8.4f %10.3f\n", t.column, t.row,
                      decibels(t.psnr).c_str(), t.ssim, t.timings.totalMs());
        out << line;
    }
    std::snprintf(line, sizeof(line), "  mean    %10s %8.4f\n", decibels(result.meanPsnr).c_str(),
                  result.meanSsim);
    out << line;
    for (std::size_t m = 0; m < result.maskNames.size(); ++m) {
        std::snprintf(line, sizeof(line), "  mask %s: mean psnr %s dB\n", result.maskNames[m].c_str(),
                      decibels(result.meanMaskPsnr[m]).c_str());
        out << line;
    }
    std::snprintf(line, sizeof(line), "  median total time %.3f ms (%s)\n", result.medianTotalMs,
                  backendName(context.backend));
    out << line;
    return out.str();
}

std::string evaluationJson(const EvaluationResult& result, const EvaluationContext& context) {
    const std::string timeKey = std::string(backendName(context.backend)) + "_ms_median";
    nlohmann::json targets = nlohmann::json::array();
    for (const TargetResult& t : result.targets) {
        nlohmann::json maskPsnr = nlohmann::json::object();
        for (std::size_t m = 0; m < result.maskNames.size(); ++m) {
            maskPsnr[result.maskNames[m]] = finiteOrNull(t.maskPsnr[m]);
        }
        targets.push_back({
            {"mask_psnr", maskPsnr},
            {"column", t.column},
            {"row", t.row},
            {"psnr", finiteOrNull(t.psnr)},
            {"ssim", t.ssim},
            {"range_min", t.range.min},
            {"range_max", t.range.max},
            {"range_ms", t.timings.rangeMs},
            {"focus_ms", t.timings.focusMs},
            {"filter_ms", t.timings.filterMs},
            {"synthesis_ms", t.timings.synthesisMs},
            {"total_ms", t.timings.totalMs()},
        });
    }
    nlohmann::json meanMaskPsnr = nlohmann::json::object();
    for (std::size_t m = 0; m < result.maskNames.size(); ++m) {
        meanMaskPsnr[result.maskNames[m]] = finiteOrNull(result.meanMaskPsnr[m]);
    }
    const nlohmann::json json = {
        {"dataset", context.dataset},
        {"stride", result.stride},
        {"inputs", {{"columns", result.inputColumns}, {"rows", result.inputRows}}},
        {"method", std::string(optionName(context.settings.method))},
        {"settings", settingsJson(context.settings)},
        {"backend", backendName(context.backend)},
        {"device", context.deviceName},
        {"mean_psnr", finiteOrNull(result.meanPsnr)},
        {"mean_ssim", result.meanSsim},
        {"mean_mask_psnr", meanMaskPsnr},
        {timeKey, result.medianTotalMs},
        {"targets", targets},
    };
    return json.dump(2) + "\n";
}

} // namespace lf::tools
