#pragma once
// `lightfield info FILE.lfa`: what a cooked asset holds (format version, metadata, codec, section sizes,
// per-view packet sizes, playback memory).
#include <string>

namespace lf::tools {

// Prints the report to stdout; `cacheMiB` is the cache budget the memory line assumes.
void printLfaInfo(const std::string& path, double cacheMiB);

// A partial cook (lightfield cook --shard): which shard, the views and cells it holds, its inputs' hashes.
void printPartialInfo(const std::string& path);

} // namespace lf::tools
