#include "CommandLine/Subcommands.hpp"

#include <algorithm>
#include <cstdio>

namespace lf::cli {

CommandGroup::CommandGroup(std::string path, std::string purpose, std::string noun, std::string epilogue)
    : path_(std::move(path)), purpose_(std::move(purpose)), noun_(std::move(noun)),
      epilogue_(std::move(epilogue)) {}

CommandGroup& CommandGroup::add(std::unique_ptr<Subcommand> child) {
    children_.push_back(std::move(child));
    return *this;
}

std::string CommandGroup::name() const {
    const std::size_t space = path_.rfind(' ');
    return space == std::string::npos ? path_ : path_.substr(space + 1);
}

std::string CommandGroup::synopsis() const {
    return name() + " " + joinList(children_, "|", [](const auto& child) { return child->name(); }) + " ...";
}

std::string CommandGroup::help() const {
    std::string out =
        "usage: " + path_ + " <" + noun_ + "> [arguments] [options]\n\n" + purpose_ + "\n\n" + noun_ + "s:\n";
    std::size_t width = 0;
    for (const auto& child : children_) {
        width = std::max(width, child->synopsis().size());
    }
    for (const auto& child : children_) {
        const std::string synopsis = child->synopsis();
        out += "  " + synopsis + std::string(width + 3 - synopsis.size(), ' ') + child->purpose() + "\n";
    }
    out += "\nRun '" + path_ + " <" + noun_ + "> --help' for its arguments and options.\n";
    return epilogue_.empty() ? out : out + "\n" + epilogue_;
}

const Subcommand* CommandGroup::find(const std::string& name) const {
    for (const auto& child : children_) {
        if (child->name() == name) {
            return child.get();
        }
    }
    return nullptr;
}

int CommandGroup::run(std::span<const std::string> arguments) const {
    if (arguments.empty()) {
        std::fputs(help().c_str(), stderr);
        return 2;
    }
    const std::string& first = arguments[0];
    if (first == "--help" || first == "-h" || first == "help") {
        std::fputs(help().c_str(), stdout);
        return 0;
    }
    if (const Subcommand* child = find(first)) {
        return child->run(arguments.subspan(1));
    }
    const std::string names = joinList(children_, ", ", [](const auto& child) { return child->name(); });
    throw UsageError("unknown " + noun_ + " '" + first + "' (" + noun_ + "s: " + names + ")");
}

} // namespace lf::cli
