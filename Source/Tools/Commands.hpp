#pragma once
// The lightfield subcommands. Each *Command.cpp declares its options once (a Command bound to its own
// arguments struct, CommandLine/Subcommands.hpp) and runs on the filled struct; this list is the one
// place a new command is added (docs/cli.md "Adding an option or a command").
#include "CommandLine/Subcommands.hpp"

#include <memory>

namespace lf::tools {

// The whole tool: `lightfield <command> ...`. Its --help lists what every declaration says.
const cli::CommandGroup& lightfieldCommands();

std::unique_ptr<cli::Subcommand> renderCommand();
std::unique_ptr<cli::Subcommand> evalCommand();
std::unique_ptr<cli::Subcommand> synthCommand();
std::unique_ptr<cli::Subcommand> infoCommand();
std::unique_ptr<cli::Subcommand> compareCommand();
std::unique_ptr<cli::Subcommand> captureCommand();
std::unique_ptr<cli::Subcommand> cookCommand();
std::unique_ptr<cli::Subcommand> extractCommand();
std::unique_ptr<cli::Subcommand> nodeRenderCommand();
std::unique_ptr<cli::Subcommand> quiltCommand();
std::unique_ptr<cli::Subcommand> lenticularCommand();
// `lightfield bench <benchmark>`.
std::unique_ptr<cli::Subcommand> benchDecodeCommand();
std::unique_ptr<cli::Subcommand> benchNodeCommand();
std::unique_ptr<cli::Subcommand> benchFocusCommand();
std::unique_ptr<cli::Subcommand> benchMapsCommand();

} // namespace lf::tools
