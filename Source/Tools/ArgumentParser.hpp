#pragma once
// A small command-line parser for the lightfield tool: declared options, GNU-style spellings
// (--name VALUE, --name=VALUE, --flag, --name[=VALUE]), positionals, and a generated --help. No
// dependencies, because a CLI parser is not worth one.
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace lf::tools {

// Bad command-line syntax: the tool prints it as one error line and exits with status 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// What the parser found. Values keep the order given, so repeatable options (--view) keep theirs.
class ParsedArguments {
public:
    bool helpRequested = false;
    std::vector<std::string> positionals;

    bool has(const std::string& name) const { return values_.count(name) != 0; }
    // The value of a single-valued option; nullopt when absent. A flag's value is "".
    std::optional<std::string> value(const std::string& name) const;
    std::vector<std::string> values(const std::string& name) const;

private:
    friend class ArgumentParser;
    std::map<std::string, std::vector<std::string>> values_;
};

class ArgumentParser {
public:
    // `command` names the command in messages ("lightfield render"); `usage` is the synopsis after it.
    ArgumentParser(std::string command, std::string usage, std::string summary);

    // An option without a value: --border.
    ArgumentParser& flag(const std::string& name, const std::string& help);
    // An option with a value: --stride K or --stride=K. Repeatable ones may be given many times.
    ArgumentParser& option(const std::string& name, const std::string& valueName, const std::string& help,
                           bool repeatable = false);
    // A flag whose value is optional and only given with '=': --saddle or --saddle=0.5.
    ArgumentParser& optionalValue(const std::string& name, const std::string& valueName,
                                  const std::string& help);
    // A required positional argument, in order.
    ArgumentParser& positional(const std::string& name, const std::string& help);
    // A heading printed in --help before the options declared after it.
    ArgumentParser& section(const std::string& title);

    // Throws UsageError naming the offending argument. --help / -h anywhere sets helpRequested and skips
    // the positional count check, so `lightfield render --help` works without a dataset.
    ParsedArguments parse(std::span<const std::string> arguments) const;
    std::string help() const;
    const std::string& command() const { return command_; }

private:
    enum class Kind { Flag, Value, OptionalValue };
    struct Option {
        std::string name; // without the leading dashes
        Kind kind = Kind::Flag;
        std::string valueName;
        std::string help;
        bool repeatable = false;
    };
    struct Entry { // an option, or a section heading when `option` is empty
        std::optional<Option> option;
        std::string heading;
    };
    const Option* find(const std::string& name) const;
    ArgumentParser& add(Option option);

    std::string command_;
    std::string usage_;
    std::string summary_;
    std::vector<Entry> entries_;
    std::vector<std::pair<std::string, std::string>> positionals_;
};

} // namespace lf::tools
