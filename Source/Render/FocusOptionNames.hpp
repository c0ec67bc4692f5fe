#pragma once
// The one spelling of every focus option, shared by the CLI, the benchmark's configuration strings,
// JSON reports and the C ABI's documentation. `names<E>()` lists (value, name) pairs in declaration
// order; parseOption throws lf::Error listing the valid names.
#include "Core/Error.hpp"
#include "Render/FocusSettings.hpp"

#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace lf {

template <class E>
using OptionNameTable = std::span<const std::pair<E, std::string_view>>;

template <class E>
OptionNameTable<E> names();
template <>
OptionNameTable<ScanMethod> names<ScanMethod>();
template <>
OptionNameTable<DispersionMetric> names<DispersionMetric>();
template <>
OptionNameTable<ColourDistance> names<ColourDistance>();
template <>
OptionNameTable<EdgeSampling> names<EdgeSampling>();
template <>
OptionNameTable<Resampling> names<Resampling>();
template <>
OptionNameTable<MapFilter> names<MapFilter>();
template <>
OptionNameTable<FocusMethod> names<FocusMethod>();
template <>
OptionNameTable<BlockPattern> names<BlockPattern>();

template <class E>
std::string_view optionName(E value) {
    for (const auto& [v, name] : names<E>()) {
        if (v == value) {
            return name;
        }
    }
    return "?";
}

// "a|b|c" for usage text and error messages.
template <class E>
std::string optionChoices() {
    std::string out;
    for (const auto& entry : names<E>()) {
        if (!out.empty()) {
            out += '|';
        }
        out.append(entry.second); // appends, not operator+: GCC 12 -O3 warns (-Wrestrict) on the latter
    }
    return out;
}

// Throws lf::Error("<what> must be one of a|b|c, got 'x'").
template <class E>
E parseOption(std::string_view what, std::string_view text) {
    for (const auto& [v, name] : names<E>()) {
        if (name == text) {
            return v;
        }
    }
    fail(Errc::InvalidArgument, what, " must be one of ", optionChoices<E>(), ", got '", text, "'");
}

} // namespace lf
