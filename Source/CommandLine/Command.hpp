#pragma once
// A command line declared once. Each option is one declaration — its name, the field it fills, its
// limits and its help — and that declaration drives parsing (--name VALUE, --name=VALUE, --flag,
// --name[=VALUE]), validation (a value outside its limits is a UsageError naming the option and the
// limits) and the generated --help (limits, choices and the default, read from the field when the
// option is declared). docs/cli.md "Adding an option or a command" shows the pattern.
#include "CommandLine/ValueParsing.hpp"

#include <concepts>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace lf::cli {

// Inclusive bounds of a numeric option.
template <class T>
struct Limits {
    T min;
    T max;
};

// The spelling of each value of an enumeration, in the order --help lists them (the shape of
// Render/FocusOptionNames.hpp's `names<E>()`).
template <class E>
using NameTable = std::span<const std::pair<E, std::string_view>>;

// UsageError when `path` is empty, lf::Error when its folder does not exist (before any work is done).
void requireWritableFolder(const std::string& option, const std::string& path);

// The value named `text`; UsageError "--<option> must be one of a|b|c, got '<text>'" otherwise.
template <class E>
E parseName(const std::string& option, const std::string& text, NameTable<E> names);

// What one declaration says about itself: what --help prints, and what tests check for every option.
struct OptionInfo {
    enum class Arity { None, One, Optional }; // --flag, --name VALUE, --name[=VALUE]
    std::string name;                         // without the dashes
    std::string valueName;                    // "" for a flag
    std::string help;                         // the full help line: text, limits, choices, default
    Arity arity = Arity::None;
    bool repeatable = false;
    bool required = false;
    std::optional<std::pair<double, double>> limits; // numeric bounds, inclusive
    std::pair<std::string, std::string> limitText;   // the bounds as typed: "0.01", "3" (float stays float)
    bool integral = false;                           // the bounds are whole numbers
    std::vector<std::string> choices;                // the names an enumerated option accepts
    // The value of the field now, as text ("" when it has none or cannot be shown): --help shows it as
    // the default at declaration time, tests read it after parsing.
    std::function<std::string()> current;
};

class Command {
public:
    // `path` is what users type ("lightfield render"), `purpose` one line for command lists, `description`
    // the paragraph of the command's --help (the purpose when empty).
    Command(std::string path, std::string purpose, std::string description = "");

    // ---- positional arguments, in order
    Command& argument(std::string name, std::string& target, std::string help);
    Command& optionalArgument(std::string name, std::optional<std::string>& target, std::string help);
    // Any number of them (at least one after required()); must be the last positional.
    Command& arguments(std::string name, std::vector<std::string>& target, std::string help);

    // A heading printed in --help before the options declared after it.
    Command& section(std::string title);

    // ---- options. Each fills `target` when given; `target`'s value at declaration is the default.
    // --name: sets a bool (or std::optional<bool>) to true.
    template <class T>
    Command& flag(std::string name, T& target, std::string help);
    // A whole number within `limits` (int, unsigned, std::optional of them).
    template <class T>
    Command& integer(std::string name, std::string valueName, T& target, Limits<long long> limits,
                     std::string help);
    // A finite number within `limits` (float, double, std::optional of them).
    template <class T>
    Command& number(std::string name, std::string valueName, T& target, Limits<double> limits,
                    std::string help);
    // One name of `names`; T is E or std::optional<E>. Lists the names in --help and in the error.
    template <class T, class E>
    Command& choice(std::string name, T& target, NameTable<E> names, std::string help);
    // Names of `names` separated by ',' or given again; the first one given replaces the default list.
    template <class E>
    Command& choiceList(std::string name, std::vector<E>& target, NameTable<E> names, std::string help);
    // Whole numbers separated by ',' or given again, each within `limits`; replace the default list.
    template <class I>
    Command& integerList(std::string name, std::string valueName, std::vector<I>& target,
                         Limits<long long> limits, std::string help);
    // "AxB", each side within `limits`, into `first` and `second` (a grid, an image size).
    Command& size(std::string name, std::string valueName, int& first, int& second, Limits<long long> limits,
                  std::string help);
    // Any text (std::string or std::optional<std::string>).
    template <class T>
    Command& text(std::string name, std::string valueName, T& target, std::string help);
    // A file the command writes: not empty, and its folder must exist, checked while parsing so a long
    // run never ends at an unwritable destination (lf::Error naming the file).
    template <class T> // std::string or std::optional<std::string>
    Command& outputFile(std::string name, T& target, std::string help);
    // Any other value: `read(text)` turns the text into it and throws UsageError (ValueParsing.hpp's
    // helpers name the option). `format(value)` shows the default in --help when given.
    template <class T, class Parse>
    Command& value(std::string name, std::string valueName, T& target, Parse read, std::string help);
    // A list: items separated by ',' or given again, each `read(item)`; the first replaces the default list.
    template <class T, class Parse>
    Command& list(std::string name, std::string valueName, std::vector<T>& target, Parse read,
                  std::string help);
    // The same, repeatable: each occurrence appends `read(text)` to `target`, in the order given.
    template <class T, class Parse>
    Command& values(std::string name, std::string valueName, std::vector<T>& target, Parse read,
                    std::string help);
    // --name turns `enabled` on; --name=VALUE also sets `target` within `limits` (--saddle[=SENS]).
    template <class T>
    Command& flagWithNumber(std::string name, std::string valueName, bool& enabled, T& target,
                            Limits<double> limits, std::string help);

    // ---- modifiers of the last declaration
    // The option or positional list must be given ("'lightfield render' needs --out DIR").
    Command& required();
    // What --help shows as the default when the field's own value does not say it ("the grid centre").
    Command& defaultText(std::string text);

    // A rule between options, run after every argument has been read (in the order declared): throws
    // UsageError, or lf::Error for a value the library refuses.
    Command& check(std::function<void()> rule);

    // Reads `arguments` into the targets. Returns false when --help or -h was given: the help is then on
    // stdout and the command exits 0 without doing anything. Throws UsageError naming the argument at
    // fault (the targets are then partly filled; nobody reads them).
    bool parse(std::span<const std::string> arguments) const;

    std::string help() const;
    // "render DATASET --view C,R ... --out DIR [options]": the path's last word, the positionals and the
    // required options.
    std::string synopsis() const;
    const std::string& path() const { return path_; }
    // The path's last word: "render".
    std::string name() const;
    const std::string& purpose() const { return purpose_; }
    std::vector<OptionInfo> options() const;

private:
    struct Option {
        OptionInfo info;          // info.help is generated from `text` and the rest of info
        std::string text;         // the help text as declared
        std::string defaultValue; // the field's value at declaration, or defaultText()
        std::function<void(const std::string& value, bool first)> apply;
    };
    struct Positional {
        std::string name;
        std::string help;
        bool optional = false;
        bool list = false;
        bool required = false; // a list that needs one entry at least
        std::function<void(const std::string& value)> apply;
    };
    struct Entry { // an option, or a section heading when `option` is -1
        int option = -1;
        std::string heading;
    };

    Command& add(OptionInfo info, std::string text, std::function<void(const std::string&, bool)> apply);
    static OptionInfo repeatedInfo(std::string name, std::string valueName);
    // The last option's numeric bounds; its choices and how its value reads (and so its default).
    template <class V>
    Command& limitLast(V min, V max) {
        OptionInfo& info = options_.back().info;
        info.limits = std::pair{double(min), double(max)};
        info.integral = std::is_integral_v<V>;
        if constexpr (std::is_integral_v<V>) {
            info.limitText = {std::to_string(min), std::to_string(max)};
        } else {
            info.limitText = {formatNumber(min), formatNumber(max)};
        }
        return *this;
    }
    Command& chooseLast(std::vector<std::string> choices, std::function<std::string()> current);
    Command& addPositional(Positional positional);
    const Option* find(std::string_view name) const;
    static std::string helpLine(const Option& option);

    std::string path_;
    std::string purpose_;
    std::string description_;
    std::vector<Option> options_;
    std::vector<Entry> entries_;
    std::vector<Positional> positionals_;
    std::vector<std::function<void()>> checks_;
    bool lastIsPositional_ = false; // what required() and defaultText() apply to
};

// ---- what the templates need

namespace detail {

template <class T>
struct Unwrap {
    using type = T;
    static constexpr bool optional = false;
};
template <class T>
struct Unwrap<std::optional<T>> {
    using type = T;
    static constexpr bool optional = true;
};

template <class T>
std::string show(const T& value) {
    if constexpr (Unwrap<T>::optional) {
        return value ? show(*value) : std::string();
    } else if constexpr (std::is_same_v<T, bool>) {
        return std::string();
    } else if constexpr (std::is_integral_v<T>) {
        return std::to_string(value);
    } else if constexpr (std::is_floating_point_v<T>) {
        return formatNumber(value);
    } else if constexpr (std::is_convertible_v<T, std::string>) {
        return std::string(value);
    } else {
        return std::string();
    }
}

template <class E>
std::string nameOf(NameTable<E> names, const E& value) {
    for (const auto& [v, name] : names) {
        if (v == value) {
            return std::string(name);
        }
    }
    return std::string();
}

template <class E>
std::vector<std::string> namesOf(NameTable<E> names) {
    std::vector<std::string> out;
    for (const auto& entry : names) {
        out.emplace_back(entry.second);
    }
    return out;
}

// Each part of "a,b,c" (empty parts dropped), so lists may be given as one option or as repeats.
std::vector<std::string> splitList(const std::string& text);

} // namespace detail

template <class E>
E parseName(const std::string& option, const std::string& text, NameTable<E> names) {
    for (const auto& [v, name] : names) {
        if (name == text) {
            return v;
        }
    }
    throwNotOneOf(option, text, detail::namesOf(names));
}

template <class T>
Command& Command::flag(std::string name, T& target, std::string help) {
    OptionInfo info;
    info.name = std::move(name);
    return add(std::move(info), std::move(help), [&target](const std::string&, bool) { target = true; });
}

template <class T, class Parse>
Command& Command::value(std::string name, std::string valueName, T& target, Parse read, std::string help) {
    OptionInfo info;
    info.name = std::move(name);
    info.valueName = std::move(valueName);
    info.arity = OptionInfo::Arity::One;
    info.current = [&target] {
        return detail::show(target);
    };
    return add(std::move(info), std::move(help),
               [&target, read](const std::string& text, bool) { target = read(text); });
}

template <class T>
Command& Command::integer(std::string name, std::string valueName, T& target, Limits<long long> limits,
                          std::string help) {
    using V = typename detail::Unwrap<T>::type;
    static_assert(std::is_integral_v<V> && !std::is_same_v<V, bool>);
    const auto read = [name, limits](const std::string& text) {
        return V(parseInteger(name, text, limits.min, limits.max));
    };
    return value(name, std::move(valueName), target, read, std::move(help)).limitLast(limits.min, limits.max);
}

template <class T>
Command& Command::number(std::string name, std::string valueName, T& target, Limits<double> limits,
                         std::string help) {
    using V = typename detail::Unwrap<T>::type;
    static_assert(std::is_floating_point_v<V>);
    const auto read = [name, limits](const std::string& text) {
        return parseNumber<V>(name, text, V(limits.min), V(limits.max));
    };
    return value(name, std::move(valueName), target, read, std::move(help))
        .limitLast(V(limits.min), V(limits.max));
}

template <class T, class E>
Command& Command::choice(std::string name, T& target, NameTable<E> names, std::string help) {
    static_assert(std::is_same_v<typename detail::Unwrap<T>::type, E>);
    const auto read = [name, names](const std::string& text) {
        return parseName(name, text, names);
    };
    return value(name, "", target, read, std::move(help))
        .chooseLast(detail::namesOf(names), [&target, names] {
            if constexpr (detail::Unwrap<T>::optional) {
                return target ? detail::nameOf(names, *target) : std::string();
            } else {
                return detail::nameOf(names, target);
            }
        });
}

template <class T>
Command& Command::text(std::string name, std::string valueName, T& target, std::string help) {
    return value(
        std::move(name), std::move(valueName), target, [](const std::string& text) { return text; },
        std::move(help));
}

template <class T>
Command& Command::outputFile(std::string name, T& target, std::string help) {
    const auto read = [name](const std::string& path) {
        requireWritableFolder(name, path);
        return path;
    };
    return value(name, "FILE", target, read, std::move(help));
}

template <class T, class Parse>
Command& Command::values(std::string name, std::string valueName, std::vector<T>& target, Parse read,
                         std::string help) {
    return add(repeatedInfo(std::move(name), std::move(valueName)), std::move(help),
               [&target, read](const std::string& text, bool) { target.push_back(read(text)); });
}

template <class T, class Parse>
Command& Command::list(std::string name, std::string valueName, std::vector<T>& target, Parse read,
                       std::string help) {
    return add(repeatedInfo(std::move(name), std::move(valueName)), std::move(help),
               [&target, read](const std::string& text, bool first) {
                   if (first) {
                       target.clear();
                   }
                   for (const std::string& part : detail::splitList(text)) {
                       target.push_back(read(part));
                   }
               });
}

template <class E>
Command& Command::choiceList(std::string name, std::vector<E>& target, NameTable<E> names, std::string help) {
    const auto read = [name, names](const std::string& text) {
        return parseName(name, text, names);
    };
    return list(name, "LIST", target, read, std::move(help))
        .chooseLast(detail::namesOf(names), [&target, names] {
            return joinList(target, ",", [names](const E& value) { return detail::nameOf(names, value); });
        });
}

template <class I>
Command& Command::integerList(std::string name, std::string valueName, std::vector<I>& target,
                              Limits<long long> limits, std::string help) {
    const auto read = [name, limits](const std::string& text) {
        return I(parseInteger(name, text, limits.min, limits.max));
    };
    return list(name, std::move(valueName), target, read, std::move(help))
        .limitLast(limits.min, limits.max)
        .chooseLast({}, [&target] {
            return joinList(target, ",", [](const I& value) { return std::to_string(value); });
        });
}

template <class T>
Command& Command::flagWithNumber(std::string name, std::string valueName, bool& enabled, T& target,
                                 Limits<double> limits, std::string help) {
    static_assert(std::is_floating_point_v<T>);
    OptionInfo info;
    info.name = name;
    info.valueName = std::move(valueName);
    info.arity = OptionInfo::Arity::Optional;
    info.current = [&target] {
        return detail::show(target);
    };
    return add(std::move(info), std::move(help),
               [&enabled, &target, name, limits](const std::string& text, bool) {
                   enabled = true;
                   if (!text.empty()) {
                       target = parseNumber<T>(name, text, T(limits.min), T(limits.max));
                   }
               })
        .limitLast(T(limits.min), T(limits.max));
}

} // namespace lf::cli
