#pragma once
// The one spelling of each codec vocabulary value, for the CLI, reports and `lightfield info`.
// Parsing throws lf::Error naming the field, the value and the accepted spellings.
#include "Codec/CodecTypes.hpp"

#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace lf::codec {

const char* codecName(VideoCodec codec);     // "vp9", "hevc"
const char* schemeName(Scheme scheme);       // "single-i", "all-intra", "gop", "one-gop"
const char* chromaName(ChromaFormat chroma); // "420", "444"
const char* matrixName(YuvMatrix matrix);    // "bt601", "bt709"
const char* rangeName(YuvRange range);       // "limited", "full"

// The tables behind the names, in the order messages list them (for the CLI's option declarations).
std::span<const std::pair<VideoCodec, std::string_view>> codecNames();
std::span<const std::pair<ChromaFormat, std::string_view>> chromaNames();
std::span<const std::pair<YuvMatrix, std::string_view>> matrixNames();
std::span<const std::pair<YuvRange, std::string_view>> rangeNames();

VideoCodec parseCodec(std::string_view text);
Scheme parseScheme(std::string_view text);
ChromaFormat parseChroma(std::string_view text);
YuvMatrix parseMatrix(std::string_view text);
YuvRange parseRange(std::string_view text);

// "single-i", "all-intra", "gop-30", "one-gop": the scheme with its GOP length where it has one.
std::string schemeLabel(Scheme scheme, int gopLength);

} // namespace lf::codec
