// lightfield: the command line of the light field engine (docs/cli.md). Every failure ends here as one
// line on stderr, "lightfield: error: <message>", with status 2 for bad usage and 1 for everything else,
// so scripts can tell a typo from a bad dataset and nothing ever aborts with a stack trace.
#include "Core/Error.hpp"
#include "Tools/Commands.hpp"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

int printError(const std::string& message, int status) {
    // One line, whatever the message holds, so scripts can grep for it.
    std::string line = message;
    for (char& c : line) {
        if (c == '\n' || c == '\r') {
            c = ' ';
        }
    }
    std::fflush(stdout);
    std::fprintf(stderr, "lightfield: error: %s\n", line.c_str());
    return status;
}

int dispatch(const std::vector<std::string>& arguments) {
    if (!arguments.empty() && arguments[0] == "--version") {
        std::printf("lightfield %s\n", LF_VERSION);
        return 0;
    }
    return lf::tools::lightfieldCommands().run(arguments);
}

} // namespace

int main(int argc, char** argv) {
    try {
        return dispatch(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const lf::cli::UsageError& error) {
        return printError(error.what(), 2);
    } catch (const lf::Error& error) {
        return printError(error.what(), 1);
    } catch (const std::bad_alloc&) {
        return printError("out of memory", 1);
    } catch (const std::exception& error) {
        return printError(error.what(), 1);
    } catch (...) {
        return printError("unexpected failure", 1);
    }
}
