#pragma once
// A tool made of subcommands ("lightfield render ...", "lightfield bench focus ..."). A subcommand is a
// declaration function, which binds a Command to a fresh arguments struct, and a run function, which
// does the work with the filled struct: parsing, --help, and the command lists of the tool's and a
// group's --help all come from the declarations.
#include "CommandLine/Command.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace lf::cli {

// A command's declaration bound to its own arguments struct: tests parse into it and read each option's
// current value (OptionInfo::current).
class CommandInstance {
public:
    virtual ~CommandInstance() = default;
    virtual const Command& command() const = 0;
};

class Subcommand {
public:
    virtual ~Subcommand() = default;
    virtual std::string name() const = 0;
    // One line for the parent's command list: the synopsis and the purpose.
    virtual std::string synopsis() const = 0;
    virtual std::string purpose() const = 0;
    // The exit status; throws UsageError (status 2) or anything else (status 1) for main() to print.
    virtual int run(std::span<const std::string> arguments) const = 0;
    // A fresh declaration over default arguments; null for a group.
    virtual std::unique_ptr<CommandInstance> instantiate() const { return nullptr; }
};

// `declare(arguments)` returns the Command whose targets are `arguments`' fields (their initial values
// are the defaults); `run(arguments)` runs after a successful parse.
template <class Arguments>
class DeclaredCommand final : public Subcommand {
public:
    using Declare = Command (*)(Arguments&);
    using Run = int (*)(const Arguments&);
    DeclaredCommand(Declare declare, Run runner) : declare_(declare), run_(runner) {}

    std::string name() const override { return Bound(declare_).command().name(); }
    std::string synopsis() const override { return Bound(declare_).command().synopsis(); }
    std::string purpose() const override { return Bound(declare_).command().purpose(); }
    int run(std::span<const std::string> arguments) const override {
        const Bound bound(declare_);
        return bound.command().parse(arguments) ? run_(bound.arguments) : 0;
    }
    std::unique_ptr<CommandInstance> instantiate() const override {
        return std::make_unique<Bound>(declare_);
    }

private:
    // The arguments and the Command that points into them, built in place and never moved.
    struct Bound final : CommandInstance {
        explicit Bound(Declare declare) : declared(declare(arguments)) {}
        Bound(const Bound&) = delete;
        Bound& operator=(const Bound&) = delete;
        const Command& command() const override { return declared; }
        Arguments arguments;
        Command declared;
    };

    Declare declare_;
    Run run_;
};

// Subcommands under one name: `lightfield` itself, or `lightfield bench`.
class CommandGroup final : public Subcommand {
public:
    // `path` as typed ("lightfield bench"); `noun` names the children in messages ("benchmark");
    // `epilogue` ends the group's --help.
    CommandGroup(std::string path, std::string purpose, std::string noun, std::string epilogue = "");
    CommandGroup& add(std::unique_ptr<Subcommand> child);
    template <class Arguments>
    CommandGroup& add(Command (*declare)(Arguments&), int (*runner)(const Arguments&)) {
        return add(std::make_unique<DeclaredCommand<Arguments>>(declare, runner));
    }

    std::string name() const override;
    std::string synopsis() const override; // "bench decode|node|focus ..."
    std::string purpose() const override { return purpose_; }
    // No arguments: the usage on stderr, status 2. --help, -h or help: the usage on stdout, status 0.
    // Otherwise the child named first runs with the rest.
    int run(std::span<const std::string> arguments) const override;
    std::string help() const;
    // The child called `name`, or null.
    const Subcommand* find(const std::string& name) const;

private:
    std::string path_;
    std::string purpose_;
    std::string noun_;
    std::string epilogue_;
    std::vector<std::unique_ptr<Subcommand>> children_;
};

} // namespace lf::cli
