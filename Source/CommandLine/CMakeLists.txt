# CommandLine: options declared once (name, field, limits, help) that drive parsing, validation and
# --help, and tools made of subcommands. Used by the `lightfield` tool and the samples; depends on Core.
add_library(lf_command_line STATIC
    ValueParsing.hpp ValueParsing.cpp
    Command.hpp Command.cpp
    Subcommands.hpp Subcommands.cpp
)
target_link_libraries(lf_command_line PUBLIC lf_core)
lf_set_warnings(lf_command_line)
