#pragma once
// How `lightfield bench focus` reports: a text table, JSON (an array of row objects), CSV and a
// quality-versus-time scatter PNG per dataset and stride with the Pareto front marked. Fields in
// docs/cli.md.
#include "Core/Image.hpp"
#include "Tools/BenchFocus.hpp"

#include <string>

namespace lf::tools {

std::string benchTable(const BenchOutcome& outcome);
std::string benchJson(const BenchOutcome& outcome);
std::string benchCsv(const BenchOutcome& outcome);
ImageRGBA8 benchPlot(const BenchOutcome& outcome);

} // namespace lf::tools
