#pragma once
// How `lightfield bench decode` reports: a table with the single-I speed-ups measured in the same run,
// the playback memory figures, and the rows as JSON (an array of objects) or CSV (docs/cli.md).
#include "Tools/BenchDecode.hpp"

#include <string>

namespace lf::tools {

// This row's median random-view time over the single-I row of the same dataset, codec and CRF (how many
// times single-I is faster); NaN when that run has no single-I row.
double singleISpeedup(const DecodeBenchOutcome& outcome, const DecodeBenchRow& row);

std::string decodeBenchTable(const DecodeBenchOutcome& outcome);
std::string decodeBenchJson(const DecodeBenchOutcome& outcome);
std::string decodeBenchCsv(const DecodeBenchOutcome& outcome);

} // namespace lf::tools
