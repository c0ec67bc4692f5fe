#pragma once
// Strict parsing of option values: the whole text must be the value ("12abc" is not 12), numbers must
// be finite and in range. Every failure is a UsageError that names the option and quotes the text.
#include <string>
#include <utility>

namespace lf::tools {

// An integer in [min, max].
int parseInt(const std::string& option, const std::string& text, int min, int max);
// A finite number in [min, max].
float parseFloat(const std::string& option, const std::string& text, float min, float max);
// "A,B": two finite numbers, e.g. a grid position or a focus range.
std::pair<float, float> parseFloatPair(const std::string& option, const std::string& text);
// "C,R": a grid view, two whole numbers >= 0 (column, row); the grid check is the caller's.
std::pair<int, int> parseViewIndex(const std::string& option, const std::string& text);
// "AxB": two positive integers, each at most `max`, e.g. a grid or image size.
std::pair<int, int> parseSize(const std::string& option, const std::string& text, int max);
// "1", "1/2", "1/4" or "1/8": the focus-map resolution relative to the output; returns the divisor.
int parseMapScale(const std::string& option, const std::string& text);
// One of `choices` (a '|'-separated list, matched exactly); returns its index.
int parseChoice(const std::string& option, const std::string& text, const std::string& choices);

// Shortest text that reads back as the same float: 2.5 -> "2.5", 3 -> "3".
std::string formatNumber(float value);

} // namespace lf::tools
