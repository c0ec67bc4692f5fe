// lightfield: the command line of the light field engine (docs/cli.md). Every failure ends here as one
// line on stderr, "lightfield: error: <message>", with status 2 for bad usage and 1 for everything else,
// so scripts can tell a typo from a bad dataset and nothing ever aborts with a stack trace.
#include "Core/Error.hpp"
#include "Tools/ArgumentParser.hpp"
#include "Tools/Commands.hpp"

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: lightfield <command> [arguments] [options]\n"
    "\n"
    "Light field rendering engine command line.\n"
    "\n"
    "commands:\n"
    "  render DATASET --view C,R --out DIR   render novel views and their focus maps\n"
    "  eval DATASET --stride K               measure view synthesis with the stride-K protocol\n"
    "  synth OUT --scene plane|layered       write a synthetic light field folder\n"
    "  info DATASET                          print a light field folder's or an .lfa's metadata\n"
    "  compare DATASET [--view C,R]          the GPU renderer against the CPU reference\n"
    "  capture SCENE.gltf --out DIR          render a glTF scene as a light field (thesis 3.7 grid)\n"
    "  cook IN OUT.lfa [--codec vp9|hevc]    encode a light field folder into an .lfa asset\n"
    "  extract FILE.lfa --view C,R OUT.png   decode one view of an .lfa asset\n"
    "  bench focus|decode|node --dataset P  benchmarks (lightfield bench --help)\n"
    "  node-render --out FILE.png            one frame of the render node: a proxy seen by a camera\n"
    "\n"
    "DATASET is a light field folder or an .lfa asset.\n"
    "\n"
    "Run 'lightfield <command> --help' for a command's options. Exit status: 0 success,\n"
    "1 error, 2 bad usage.\n";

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
    if (arguments.empty()) {
        std::fputs(kUsage, stderr);
        return 2;
    }
    const std::string& command = arguments[0];
    const std::span<const std::string> rest(arguments.data() + 1, arguments.size() - 1);
    if (command == "-h" || command == "--help" || command == "help") {
        std::fputs(kUsage, stdout);
        return 0;
    }
    if (command == "--version") {
        std::printf("lightfield %s\n", LF_VERSION);
        return 0;
    }
    if (command == "render") {
        return lf::tools::runRender(rest);
    }
    if (command == "eval") {
        return lf::tools::runEval(rest);
    }
    if (command == "synth") {
        return lf::tools::runSynth(rest);
    }
    if (command == "info") {
        return lf::tools::runInfo(rest);
    }
    if (command == "compare") {
        return lf::tools::runCompare(rest);
    }
    if (command == "capture") {
        return lf::tools::runCapture(rest);
    }
    if (command == "cook") {
        return lf::tools::runCook(rest);
    }
    if (command == "extract") {
        return lf::tools::runExtract(rest);
    }
    if (command == "node-render") {
        return lf::tools::runNodeRender(rest);
    }
    if (command == "bench") {
        return lf::tools::runBench(rest);
    }
    throw lf::tools::UsageError("unknown command '" + command +
                                "' (commands: render, eval, synth, info, compare, capture, cook, extract, "
                                "bench, node-render)");
}

} // namespace

int main(int argc, char** argv) {
    try {
        return dispatch(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const lf::tools::UsageError& error) {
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
