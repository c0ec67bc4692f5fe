#pragma once
// Strict parsing of option values: the whole text must be the value ("12abc" is not 12), numbers must be
// finite and in range. Every failure is a UsageError that names the option and quotes the text, e.g.
// "--hypotheses expects an integer in 2..256, got '1'". Command.hpp uses these for its declarations;
// value() declarations use them for compound values (pairs, sizes).
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lf::cli {

// Bad command-line syntax: a tool prints it as one error line and exits with status 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "--<option> expects <expected>, got '<text>'".
[[noreturn]] void throwExpected(const std::string& option, const std::string& text,
                                const std::string& expected);
// "--<option> must be one of a|b|c, got '<text>'" (the spelling of Render/FocusOptionNames' errors).
[[noreturn]] void throwNotOneOf(const std::string& option, const std::string& text,
                                const std::vector<std::string>& names);

// A whole number in [min, max]; a leading '+' is allowed.
long long parseInteger(const std::string& option, const std::string& text, long long min, long long max);

// A finite number in [min, max] (float or double, parsed at that precision).
template <class T>
T parseNumber(const std::string& option, const std::string& text, T min, T max);

// "A,B": two finite numbers, e.g. a grid position or a focus range.
std::pair<float, float> parseFloatPair(const std::string& option, const std::string& text);
// "C,R": a grid view, two whole numbers >= 0 (column, row); the grid check is the caller's.
std::pair<int, int> parseViewIndex(const std::string& option, const std::string& text);
// "AxB": two whole numbers, each in [min, max], e.g. a grid or an image size.
std::pair<int, int> parseSize(const std::string& option, const std::string& text, int min, int max);
// "A,B,C,...": finite numbers in [min, max], as many as given.
std::vector<float> parseFloatList(const std::string& option, const std::string& text, float min, float max);

// The items as text, `separator` between them: joinList(names, "|", ...) -> "a|b|c".
template <class Range, class Format>
std::string joinList(const Range& items, std::string_view separator, Format format) {
    std::string out;
    for (const auto& item : items) {
        if (!out.empty()) {
            out.append(separator);
        }
        out.append(format(item));
    }
    return out;
}

// Shortest text that reads back as the same number: 2.5 -> "2.5", 3 -> "3".
std::string formatNumber(float value);
std::string formatNumber(double value);

// ---- implementation

namespace detail {
// from_chars over the whole text, with one leading '+' allowed (users type it).
template <class T>
bool parseWhole(const std::string& text, T& value) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') {
        ++begin;
    }
    const auto [ptr, error] = std::from_chars(begin, end, value);
    return error == std::errc() && ptr == end && begin != end;
}
} // namespace detail

template <class T>
T parseNumber(const std::string& option, const std::string& text, T min, T max) {
    T value = 0;
    if (!detail::parseWhole(text, value) || !std::isfinite(value) || value < min || value > max) {
        throwExpected(option, text, "a number in " + formatNumber(min) + ".." + formatNumber(max));
    }
    return value;
}

} // namespace lf::cli
