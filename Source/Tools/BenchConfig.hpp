#pragma once
// The configurations `lightfield bench focus` compares. A configuration is written as a spec string of
// comma-separated key=value pairs over the FocusSettings defaults, with the option spellings of
// Render/FocusOptionNames.hpp, optionally named: "NAME:SPEC". Keys:
//   scan, dispersion, colour, edges   the option names (e.g. scan=pyramid, dispersion=erange)
//   views=4|16  block=single|pinwheel  hypotheses=N  radius=PX  map-scale=1|1/2|1/4|1/8
//   filters=median+kuwahara+snn|none (a chain joined by '+')  saddle[=SENS]  border
// An empty spec is the defaults. Unnamed configurations are named by their spec ("default" if empty).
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
