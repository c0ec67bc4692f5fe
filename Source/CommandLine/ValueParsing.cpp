#include "CommandLine/ValueParsing.hpp"

namespace lf::cli {

namespace {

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

void throwExpected(const std::string& option, const std::string& text, const std::string& expected) {
    throw UsageError("--" + option + " expects " + expected + ", got '" + text + "'");
}

void throwNotOneOf(const std::string& option, const std::string& text,
                   const std::vector<std::string>& names) {
    const std::string list = joinList(names, "|", [](const std::string& name) { return name; });
    throw UsageError("--" + option + " must be one of " + list + ", got '" + text + "'");
}

long long parseInteger(const std::string& option, const std::string& text, long long min, long long max) {
    long long value = 0;
    if (!detail::parseWhole(text, value) || value < min || value > max) {
        throwExpected(option, text, "an integer in " + std::to_string(min) + ".." + std::to_string(max));
    }
    return value;
}

std::pair<float, float> parseFloatPair(const std::string& option, const std::string& text) {
    const std::vector<std::string> parts = split(text, ',');
    float a = 0.0f, b = 0.0f;
    if (parts.size() != 2 || !detail::parseWhole(parts[0], a) || !detail::parseWhole(parts[1], b) ||
        !std::isfinite(a) || !std::isfinite(b)) {
        throwExpected(option, text, "two numbers A,B");
    }
    return {a, b};
}

std::pair<int, int> parseViewIndex(const std::string& option, const std::string& text) {
    const std::vector<std::string> parts = split(text, ',');
    long long a = 0, b = 0;
    if (parts.size() != 2 || !detail::parseWhole(parts[0], a) || !detail::parseWhole(parts[1], b) || a < 0 ||
        b < 0 || a > 1000000 || b > 1000000) {
        throwExpected(option, text, "a view C,R of two whole numbers, column then row");
    }
    return {int(a), int(b)};
}

std::pair<int, int> parseSize(const std::string& option, const std::string& text, int min, int max) {
    const std::vector<std::string> parts = split(text, 'x');
    long long a = 0, b = 0;
    if (parts.size() != 2 || !detail::parseWhole(parts[0], a) || !detail::parseWhole(parts[1], b) ||
        a < min || b < min || a > max || b > max) {
        throwExpected(option, text,
                      "a size AxB with each side in " + std::to_string(min) + ".." + std::to_string(max));
    }
    return {int(a), int(b)};
}

std::vector<float> parseFloatList(const std::string& option, const std::string& text, float min, float max) {
    std::vector<float> values;
    for (const std::string& part : split(text, ',')) {
        values.push_back(parseNumber(option, part, min, max));
    }
    return values;
}

std::string formatNumber(float value) {
    char buffer[32];
    const auto [ptr, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return error == std::errc() ? std::string(buffer, ptr) : std::to_string(value);
}

std::string formatNumber(double value) {
    char buffer[32];
    const auto [ptr, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return error == std::errc() ? std::string(buffer, ptr) : std::to_string(value);
}

} // namespace lf::cli
