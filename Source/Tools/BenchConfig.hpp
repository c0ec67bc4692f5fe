#pragma once
// The configurations `lightfield bench focus` compares. A configuration is written as a spec string of
// comma-separated key[=value] pairs over the FocusSettings defaults, optionally named: "NAME:SPEC". The
// keys are the focus options of `lightfield render` without "--" (Tools/CommonOptions.hpp), so they are
// spelled as Render/FocusOptionNames.hpp spells them: scan=pyramid, dispersion=erange, colour=wyuv,
// edges=alternate, views=16, block=single, hypotheses=24, filters=median+kuwahara (a chain joined by
// '+'), saddle[=SENS], border, ... A later key replaces an earlier one. An empty spec is the defaults;
// an unnamed configuration is named by its spec ("default" if empty).
#include "Render/FocusSettings.hpp"

#include <string>
#include <vector>

namespace lf::tools {

struct BenchConfig {
    std::string name;
    std::string spec;
    FocusSettings settings;
};

// Throws UsageError naming the configuration and the bad key or value (with the valid choices).
BenchConfig parseBenchConfig(const std::string& text);

// The name of the configuration the ratios are measured against, and its spec: brute force over 32
// hypotheses with the variance, every other option spelled out so later default changes leave it alone.
inline constexpr const char* kBaselineName = "baseline";
std::string baselineSpec();

// The built-in set (the baseline first), covering docs/benchmarks.md's comparisons: pyramid scan,
// element-wise range, 16 views, the default configuration, the filters and the thesis' best.
std::vector<std::string> builtInBenchConfigs();

} // namespace lf::tools
