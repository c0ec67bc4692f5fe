#include "Tools/ArgumentParser.hpp"

#include <algorithm>
#include <sstream>

namespace lf::tools {

std::optional<std::string> ParsedArguments::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end() || it->second.empty()) {
        return std::nullopt;
    }
    return it->second.back();
}

std::vector<std::string> ParsedArguments::values(const std::string& name) const {
    const auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

ArgumentParser::ArgumentParser(std::string command, std::string usage, std::string summary)
    : command_(std::move(command)), usage_(std::move(usage)), summary_(std::move(summary)) {}

ArgumentParser& ArgumentParser::add(Option option) {
    // Declaring a name twice is a programmer error; keep the first so --help stays truthful.
    if (find(option.name) == nullptr) {
        entries_.push_back({std::move(option), {}});
    }
    return *this;
}

ArgumentParser& ArgumentParser::flag(const std::string& name, const std::string& help) {
    return add({name, Kind::Flag, "", help, false});
}

ArgumentParser& ArgumentParser::option(const std::string& name, const std::string& valueName,
                                       const std::string& help, bool repeatable) {
    return add({name, Kind::Value, valueName, help, repeatable});
}

ArgumentParser& ArgumentParser::optionalValue(const std::string& name, const std::string& valueName,
                                              const std::string& help) {
    return add({name, Kind::OptionalValue, valueName, help, false});
}

ArgumentParser& ArgumentParser::positional(const std::string& name, const std::string& help) {
    positionals_.emplace_back(name, help);
    return *this;
}

ArgumentParser& ArgumentParser::section(const std::string& title) {
    entries_.push_back({std::nullopt, title});
    return *this;
}

const ArgumentParser::Option* ArgumentParser::find(const std::string& name) const {
    for (const Entry& entry : entries_) {
        if (entry.option && entry.option->name == name) {
            return &*entry.option;
        }
    }
    return nullptr;
}

ParsedArguments ArgumentParser::parse(std::span<const std::string> arguments) const {
    ParsedArguments parsed;
    bool optionsEnded = false;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (optionsEnded || argument.size() < 2 || argument[0] != '-' || argument == "-") {
            parsed.positionals.push_back(argument);
            continue;
        }
        if (argument == "--") {
            optionsEnded = true;
            continue;
        }
        if (argument == "-h" || argument == "--help") {
            parsed.helpRequested = true;
            continue;
        }
        if (argument[1] != '-') {
            throw UsageError("unknown option '" + argument + "' for '" + command_ +
                             "' (options start with --)");
        }
        const std::size_t equals = argument.find('=');
        const std::string name =
            argument.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
        const Option* option = find(name);
        if (option == nullptr) {
            throw UsageError("unknown option '--" + name + "' for '" + command_ + "'");
        }
        std::string value;
        switch (option->kind) {
        case Kind::Flag:
            if (equals != std::string::npos) {
                throw UsageError("option '--" + name + "' takes no value, got '" + argument + "'");
            }
            break;
        case Kind::OptionalValue:
            if (equals != std::string::npos) {
                value = argument.substr(equals + 1);
            }
            break;
        case Kind::Value:
            if (equals != std::string::npos) {
                value = argument.substr(equals + 1);
            } else if (i + 1 < arguments.size()) {
                value = arguments[++i];
            } else {
                throw UsageError("option '--" + name + "' needs a value (" + option->valueName + ")");
            }
            break;
        }
        std::vector<std::string>& slot = parsed.values_[name];
        if (!slot.empty() && !option->repeatable) {
            throw UsageError("option '--" + name + "' is given more than once");
        }
        slot.push_back(value);
    }
    if (parsed.helpRequested) {
        return parsed;
    }
    if (parsed.positionals.size() < positionals_.size()) {
        throw UsageError("'" + command_ + "' needs " + positionals_[parsed.positionals.size()].first +
                         " (see '" + command_ + " --help')");
    }
    if (parsed.positionals.size() > positionals_.size()) {
        throw UsageError("unexpected argument '" + parsed.positionals[positionals_.size()] + "' for '" +
                         command_ + "'");
    }
    return parsed;
}

std::string ArgumentParser::help() const {
    std::ostringstream out;
    out << "usage: " << command_ << " " << usage_ << "\n\n" << summary_ << "\n";
    constexpr std::size_t kColumn = 24;
    const auto row = [&](const std::string& left, const std::string& text) {
        out << "  " << left;
        if (left.size() + 2 >= kColumn) {
            out << "\n" << std::string(kColumn, ' ');
        } else {
            out << std::string(kColumn - left.size() - 2, ' ');
        }
        out << text << "\n";
    };
    if (!positionals_.empty()) {
        out << "\narguments:\n";
        for (const auto& [name, text] : positionals_) {
            row(name, text);
        }
    }
    out << "\noptions:\n";
    row("-h, --help", "show this help and exit");
    for (const Entry& entry : entries_) {
        if (!entry.option) {
            out << "\n" << entry.heading << ":\n";
            continue;
        }
        const Option& option = *entry.option;
        std::string left = "--" + option.name;
        if (option.kind == Kind::Value) {
            left += " " + option.valueName;
        } else if (option.kind == Kind::OptionalValue) {
            left += "[=" + option.valueName + "]";
        }
        row(left, option.help + (option.repeatable ? " (repeatable)" : ""));
    }
    return out.str();
}

} // namespace lf::tools
