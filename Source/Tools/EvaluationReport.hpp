#pragma once
// How `lightfield eval` reports an evaluation: a text table for people, JSON for scripts (fields in
// docs/cli.md). Kept apart from the command so the format has one home.
#include "Render/Evaluation.hpp"
#include "Tools/RendererBackend.hpp"

#include <string>

namespace lf::tools {

struct EvaluationContext {
    std::string dataset;
    FocusSettings settings;
    Backend backend = Backend::Gpu;
    std::string deviceName;
};

// Per target: position, PSNR, SSIM, total time; then the means and the median time.
std::string evaluationTable(const EvaluationResult& result, const EvaluationContext& context);

// The JSON report. The median time is "<backend>_ms_median" (gpu_ms_median or cpu_ms_median), so a
// CPU figure is never mistaken for a GPU one. Infinite PSNR (an exact rendering) is written as null.
std::string evaluationJson(const EvaluationResult& result, const EvaluationContext& context);

} // namespace lf::tools
