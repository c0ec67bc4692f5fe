#pragma once
// Runs the real `lightfield` binary (LF_TOOL_PATH, set by CMake) the way a user or a script does, with
// stdout and stderr captured to files and the exit status returned. posix_spawn + files rather than
// pipes: no deadlock however much the tool prints.
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

extern char** environ;

namespace lf::test {

struct ToolRun {
    int status = -1; // exit status; 128 + signal when the tool was killed (a crash)
    std::string out;
    std::string err;

    // Lines of stderr that are the tool's error line.
    int errorLines() const {
        std::istringstream lines(err);
        int count = 0;
        for (std::string line; std::getline(lines, line);) {
            count += line.rfind("lightfield: error: ", 0) == 0 ? 1 : 0;
        }
        return count;
    }
    int stderrLines() const {
        int count = 0;
        for (char c : err) {
            count += c == '\n' ? 1 : 0;
        }
        return count;
    }
};

inline std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `scratch` is a folder of the test's own for the captured output.
inline ToolRun runTool(const std::vector<std::string>& arguments, const std::filesystem::path& scratch) {
    const std::string outPath = (scratch / "tool.stdout").string();
    const std::string errPath = (scratch / "tool.stderr").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);

    std::vector<std::string> all{LF_TOOL_PATH};
    all.insert(all.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& argument : all) {
        argv.push_back(argument.data());
    }
    argv.push_back(nullptr);

    ToolRun run;
    pid_t pid = 0;
    if (posix_spawn(&pid, LF_TOOL_PATH, &actions, nullptr, argv.data(), environ) == 0) {
        int wstatus = 0;
        waitpid(pid, &wstatus, 0);
        run.status = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    }
    posix_spawn_file_actions_destroy(&actions);
    run.out = readText(outPath);
    run.err = readText(errPath);
    return run;
}

} // namespace lf::test
