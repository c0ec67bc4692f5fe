#pragma once
// Options of the commands that encode light fields (cook, bench decode), declared once for both.
#include "Codec/CodecTypes.hpp"
#include "CommandLine/Command.hpp"

#include <string>

namespace lf::tools {

struct SchemeChoice {
    codec::Scheme scheme = codec::Scheme::SingleI;
    int gopLength = 0; // Scheme::Gop only
};

// single-i, all-intra (or all-i), one-gop, gop-N (or gop:N); UsageError naming --`option` otherwise.
SchemeChoice parseSchemeChoice(const std::string& option, const std::string& text);
// "gop-30", "single-i": as parseSchemeChoice reads it back.
std::string schemeChoiceName(const SchemeChoice& choice);

// --chroma 420|444 and --bit-depth 8|10.
void addPixelFormatOptions(cli::Command& command, codec::ChromaFormat& chroma, int& bitDepth);

// UsageError unless `crf` is 0 (the codec's default) or within the codec's scale (codec::maxCrf).
void requireCrfFits(const std::string& option, int crf, codec::VideoCodec codec);

} // namespace lf::tools
