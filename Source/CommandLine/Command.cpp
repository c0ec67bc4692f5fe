#include "CommandLine/Command.hpp"

#include "Core/Error.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace lf::cli {

namespace detail {

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        if (end > start) {
            parts.push_back(text.substr(start, end - start));
        }
        start = end + 1;
    }
    return parts;
}

} // namespace detail

namespace {

// Short choice lists are the value's name ("--views 4|16"); long ones are listed in the help text.
constexpr std::size_t kLongestChoiceValueName = 24;

std::string joined(const std::vector<std::string>& names) {
    return joinList(names, "|", [](const std::string& name) { return name; });
}

std::string upper(std::string text) {
    for (char& c : text) {
        c = c == '-' ? '_' : char(std::toupper(static_cast<unsigned char>(c)));
    }
    return text;
}

std::string limitsText(const OptionInfo& info) {
    return info.limits ? info.limitText.first + ".." + info.limitText.second : "";
}

} // namespace

void requireWritableFolder(const std::string& option, const std::string& path) {
    if (path.empty()) {
        throw UsageError("--" + option + " expects a file name");
    }
    const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
    std::error_code error;
    if (!std::filesystem::is_directory(parent, error)) {
        fail(Errc::InvalidArgument, "cannot write --", option, " ", path, ": folder ", parent.string(),
             " does not exist");
    }
}

Command::Command(std::string path, std::string purpose, std::string description)
    : path_(std::move(path)), purpose_(std::move(purpose)), description_(std::move(description)) {}

Command& Command::add(OptionInfo info, std::string text,
                      std::function<void(const std::string&, bool)> apply) {
    if (find(info.name) != nullptr) { // a programmer error, met by any test that runs the command
        throw std::logic_error("option --" + info.name + " of '" + path_ + "' is declared twice");
    }
    Option option{std::move(info), std::move(text), "", std::move(apply)};
    if (option.info.current) {
        option.defaultValue = option.info.current();
    }
    entries_.push_back({int(options_.size()), {}});
    options_.push_back(std::move(option));
    lastIsPositional_ = false;
    return *this;
}

OptionInfo Command::repeatedInfo(std::string name, std::string valueName) {
    OptionInfo info;
    info.name = std::move(name);
    info.valueName = std::move(valueName);
    info.arity = OptionInfo::Arity::One;
    info.repeatable = true;
    return info;
}

Command& Command::chooseLast(std::vector<std::string> choices, std::function<std::string()> current) {
    Option& option = options_.back();
    if (!choices.empty() && option.info.valueName.empty()) {
        const std::string names = joined(choices);
        option.info.valueName = names.size() <= kLongestChoiceValueName ? names : upper(option.info.name);
    }
    option.info.choices = std::move(choices);
    option.info.current = std::move(current);
    option.defaultValue = option.info.current();
    return *this;
}

Command& Command::addPositional(Positional positional) {
    positionals_.push_back(std::move(positional));
    lastIsPositional_ = true;
    return *this;
}

Command& Command::argument(std::string name, std::string& target, std::string help) {
    return addPositional(
        {std::move(name), std::move(help), false, false, false, [&target](const std::string& value) {
             target = value;
         }});
}

Command& Command::optionalArgument(std::string name, std::optional<std::string>& target, std::string help) {
    return addPositional(
        {std::move(name), std::move(help), true, false, false, [&target](const std::string& value) {
             target = value;
         }});
}

Command& Command::arguments(std::string name, std::vector<std::string>& target, std::string help) {
    return addPositional(
        {std::move(name), std::move(help), true, true, false, [&target](const std::string& value) {
             target.push_back(value);
         }});
}

Command& Command::section(std::string title) {
    entries_.push_back({-1, std::move(title)});
    return *this;
}

Command& Command::size(std::string name, std::string valueName, int& first, int& second,
                       Limits<long long> limits, std::string help) {
    OptionInfo info;
    info.name = name;
    info.valueName = std::move(valueName);
    info.arity = OptionInfo::Arity::One;
    info.current = [&first, &second] {
        return std::to_string(first) + "x" + std::to_string(second);
    };
    // The bounds are per side, so they are the help's words rather than OptionInfo::limits.
    help += ", each side " + std::to_string(limits.min) + ".." + std::to_string(limits.max);
    return add(std::move(info), std::move(help),
               [&first, &second, name, limits](const std::string& text, bool) {
                   std::tie(first, second) = parseSize(name, text, int(limits.min), int(limits.max));
               });
}

Command& Command::required() {
    if (lastIsPositional_ && !positionals_.empty()) {
        positionals_.back().required = true;
    } else if (!options_.empty()) {
        options_.back().info.required = true;
    }
    return *this;
}

Command& Command::defaultText(std::string text) {
    if (!options_.empty() && !lastIsPositional_) {
        options_.back().defaultValue = std::move(text);
    }
    return *this;
}

Command& Command::check(std::function<void()> rule) {
    checks_.push_back(std::move(rule));
    return *this;
}

const Command::Option* Command::find(std::string_view name) const {
    for (const Option& option : options_) {
        if (option.info.name == name) {
            return &option;
        }
    }
    return nullptr;
}

bool Command::parse(std::span<const std::string> arguments) const {
    // First read every argument, so --help works whatever else is on the line; then apply them.
    std::vector<std::pair<const Option*, std::string>> given;
    std::vector<std::string> positionals;
    bool helpRequested = false;
    bool optionsEnded = false;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (optionsEnded || argument.size() < 2 || argument[0] != '-' || argument == "-") {
            positionals.push_back(argument);
            continue;
        }
        if (argument == "--") {
            optionsEnded = true;
            continue;
        }
        if (argument == "-h" || argument == "--help") {
            helpRequested = true;
            continue;
        }
        if (argument[1] != '-') {
            throw UsageError("unknown option '" + argument + "' for '" + path_ + "' (options start with --)");
        }
        const std::size_t equals = argument.find('=');
        const std::string name =
            argument.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
        const Option* option = find(name);
        if (option == nullptr) {
            throw UsageError("unknown option '--" + name + "' for '" + path_ + "'");
        }
        std::string value;
        switch (option->info.arity) {
        case OptionInfo::Arity::None:
            if (equals != std::string::npos) {
                throw UsageError("option '--" + name + "' takes no value, got '" + argument + "'");
            }
            break;
        case OptionInfo::Arity::Optional:
            if (equals != std::string::npos) {
                value = argument.substr(equals + 1);
            }
            break;
        case OptionInfo::Arity::One:
            if (equals != std::string::npos) {
                value = argument.substr(equals + 1);
            } else if (i + 1 < arguments.size()) {
                value = arguments[++i];
            } else {
                throw UsageError("option '--" + name + "' needs a value (" + option->info.valueName + ")");
            }
            break;
        }
        const bool again =
            std::any_of(given.begin(), given.end(), [&](const auto& g) { return g.first == option; });
        if (again && !option->info.repeatable) {
            throw UsageError("option '--" + name + "' is given more than once");
        }
        given.emplace_back(option, std::move(value));
    }
    if (helpRequested) {
        std::fputs(help().c_str(), stdout);
        return false;
    }

    std::size_t next = 0;
    for (const Positional& positional : positionals_) {
        if (next == positionals.size()) {
            if (!positional.optional || positional.required) {
                throw UsageError("'" + path_ + "' needs " + positional.name + " (see '" + path_ +
                                 " --help')");
            }
            break;
        }
        do {
            positional.apply(positionals[next++]);
        } while (positional.list && next < positionals.size());
    }
    if (next < positionals.size()) {
        throw UsageError("unexpected argument '" + positionals[next] + "' for '" + path_ + "'");
    }
    for (std::size_t i = 0; i < given.size(); ++i) {
        const bool first = std::none_of(given.begin(), given.begin() + std::ptrdiff_t(i),
                                        [&](const auto& g) { return g.first == given[i].first; });
        given[i].first->apply(given[i].second, first);
    }
    for (const Option& option : options_) {
        const bool present =
            std::any_of(given.begin(), given.end(), [&](const auto& g) { return g.first == &option; });
        if (option.info.required && !present) {
            throw UsageError("'" + path_ + "' needs " + (option.info.repeatable ? "at least one " : "") +
                             "--" + option.info.name + " " + option.info.valueName);
        }
    }
    for (const auto& rule : checks_) {
        rule();
    }
    return true;
}

std::string Command::helpLine(const Option& option) {
    const OptionInfo& info = option.info;
    std::string line = option.text;
    if (const std::string limits = limitsText(info); !limits.empty()) {
        line += ", " + limits;
    }
    if (!info.choices.empty() && info.valueName != joined(info.choices)) {
        line += ": " + joined(info.choices);
    }
    if (!option.defaultValue.empty() && !info.required) {
        line += " (default " + option.defaultValue + ")";
    }
    if (info.required) {
        line += " (required)";
    } else if (info.repeatable) {
        line += " (repeatable)";
    }
    return line;
}

std::vector<OptionInfo> Command::options() const {
    std::vector<OptionInfo> out;
    for (const Option& option : options_) {
        out.push_back(option.info);
        out.back().help = helpLine(option);
    }
    return out;
}

std::string Command::name() const {
    const std::size_t space = path_.rfind(' ');
    return space == std::string::npos ? path_ : path_.substr(space + 1);
}

std::string Command::synopsis() const {
    std::string out = name();
    for (const Positional& positional : positionals_) {
        const std::string name = positional.list ? positional.name + "..." : positional.name;
        out += " " + (positional.optional && !positional.required ? "[" + name + "]" : name);
    }
    bool optional = false;
    for (const Option& option : options_) {
        if (option.info.required) {
            out += " --" + option.info.name + " " + option.info.valueName;
        } else {
            optional = true;
        }
    }
    return optional ? out + " [options]" : out;
}

std::string Command::help() const {
    std::ostringstream out;
    const std::size_t space = path_.rfind(' ');
    out << "usage: " << (space == std::string::npos ? "" : path_.substr(0, space + 1)) << synopsis() << "\n\n"
        << (description_.empty() ? purpose_ : description_) << "\n";
    // Options left, their help from column 24, wrapped at 100 columns.
    constexpr std::size_t kColumn = 24;
    constexpr std::size_t kWidth = 100;
    const auto row = [&](const std::string& left, const std::string& text) {
        out << "  " << left;
        std::size_t column = left.size() + 2;
        if (column >= kColumn) {
            out << "\n";
            column = 0;
        }
        std::istringstream words(text);
        bool first = true;
        for (std::string word; words >> word; first = false) {
            if (!first && column + 1 + word.size() > kWidth) {
                out << "\n";
                column = 0;
            }
            if (column < kColumn) {
                out << std::string(kColumn - column, ' ');
                column = kColumn;
            } else {
                out << ' ';
                ++column;
            }
            out << word;
            column += word.size();
        }
        out << "\n";
    };
    if (!positionals_.empty()) {
        out << "\narguments:\n";
        for (const Positional& positional : positionals_) {
            row(positional.name, positional.help);
        }
    }
    out << "\noptions:\n";
    row("-h, --help", "show this help and exit");
    for (const Entry& entry : entries_) {
        if (entry.option < 0) {
            out << "\n" << entry.heading << ":\n";
            continue;
        }
        const Option& option = options_[std::size_t(entry.option)];
        std::string left = "--" + option.info.name;
        if (option.info.arity == OptionInfo::Arity::One) {
            left += " " + option.info.valueName;
        } else if (option.info.arity == OptionInfo::Arity::Optional) {
            left += "[=" + option.info.valueName + "]";
        }
        row(left, helpLine(option));
    }
    return out.str();
}

} // namespace lf::cli
