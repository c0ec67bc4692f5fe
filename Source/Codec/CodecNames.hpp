#pragma once
// The one spelling of each codec vocabulary value, for the CLI, reports and `lightfield info`.
// Parsing throws lf::Error naming the field, the value and the accepted spellings.
#include "Codec/CodecTypes.hpp"

#include <string>
#include <string_view>

namespace lf::codec {

const char* codecName(VideoCodec codec);     // "vp9", "hevc"
const char* schemeName(Scheme scheme);       // "single-i", "all-intra", "gop", "one-gop"
const char* chromaName(ChromaFormat chroma); // "420", "444"
const char* matrixName(YuvMatrix matrix);    // "bt601", "bt709"
const char* rangeName(YuvRange range);       // "limited", "full"

VideoCodec parseCodec(std::string_view text);
Scheme parseScheme(std::string_view text);
ChromaFormat parseChroma(std::string_view text);
YuvMatrix parseMatrix(std::string_view text);
YuvRange parseRange(std::string_view text);

// "single-i", "all-intra", "gop-30", "one-gop": the scheme with its GOP length where it has one.
std::string schemeLabel(Scheme scheme, int gopLength);

} // namespace lf::codec
