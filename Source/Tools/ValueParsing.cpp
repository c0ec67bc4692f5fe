#include "Tools/ValueParsing.hpp"

#include "Tools/ArgumentParser.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

namespace lf::tools {

namespace {

[[noreturn]] void bad(const std::string& option, const std::string& text, const std::string& expected) {
    throw UsageError("--" + option + " expects " + expected + ", got '" + text + "'");
}

template <typename T>
bool parseWhole(const std::string& text, T& value) {
    const char* begin = text.data();
    const char* end = begin + text.size();
    // from_chars accepts no leading '+', which users type: allow one.
    if (begin != end && *begin == '+') {
        ++begin;
    }
    const auto [ptr, error] = std::from_chars(begin, end, value);
    return error == std::errc() && ptr == end && begin != end;
}

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t at = text.find(separator, start);
        parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
        if (at == std::string::npos) {
            return parts;
        }
        start = at + 1;
    }
}

} // namespace

int parseInt(const std::string& option, const std::string& text, int min, int max) {
    const std::string expected = "an integer in " + std::to_string(min) + ".." + std::to_string(max);
    long long value = 0;
    if (!parseWhole(text, value) || value < min || value > max) {
        bad(option, text, expected);
    }
    return int(value);
}

float parseFloat(const std::string& option, const std::string& text, float min, float max) {
    float value = 0.0f;
    if (!parseWhole(text, value) || !std::isfinite(value) || value < min || value > max) {
        bad(option, text, "a number in " + formatNumber(min) + ".." + formatNumber(max));
    }
    return value;
}

std::pair<float, float> parseFloatPair(const std::string& option, const std::string& text) {
    const std::vector<std::string> parts = split(text, ',');
    float a = 0.0f, b = 0.0f;
    if (parts.size() != 2 || !parseWhole(parts[0], a) || !parseWhole(parts[1], b) || !std::isfinite(a) ||
        !std::isfinite(b)) {
        bad(option, text, "two numbers A,B");
    }
    return {a, b};
}

std::pair<int, int> parseViewIndex(const std::string& option, const std::string& text) {
    const std::vector<std::string> parts = split(text, ',');
    long long a = 0, b = 0;
    if (parts.size() != 2 || !parseWhole(parts[0], a) || !parseWhole(parts[1], b) || a < 0 || b < 0 ||
        a > 1000000 || b > 1000000) {
        bad(option, text, "a view C,R of two whole numbers, column then row");
    }
    return {int(a), int(b)};
}

std::pair<int, int> parseSize(const std::string& option, const std::string& text, int max) {
    const std::vector<std::string> parts = split(text, 'x');
    long long a = 0, b = 0;
    if (parts.size() != 2 || !parseWhole(parts[0], a) || !parseWhole(parts[1], b) || a < 1 || b < 1 ||
        a > max || b > max) {
        bad(option, text, "a size AxB with each side in 1.." + std::to_string(max));
    }
    return {int(a), int(b)};
}

int parseMapScale(const std::string& option, const std::string& text) {
    for (int divisor : {1, 2, 4, 8}) {
        if (text == (divisor == 1 ? std::string("1") : "1/" + std::to_string(divisor))) {
            return divisor;
        }
    }
    bad(option, text, "1, 1/2, 1/4 or 1/8");
}

int parseChoice(const std::string& option, const std::string& text, const std::string& choices) {
    const std::vector<std::string> names = split(choices, '|');
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == text) {
            return int(i);
        }
    }
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) {
        list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    }
    bad(option, text, list);
}

std::string formatNumber(float value) {
    char buffer[32];
    const auto [ptr, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return error == std::errc() ? std::string(buffer, ptr) : std::to_string(value);
}

} // namespace lf::tools
