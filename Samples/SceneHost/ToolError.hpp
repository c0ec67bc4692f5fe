#pragma once
// How the sample's programs end on an error: one line on stderr, "TOOL: error: MESSAGE" (line breaks in the
// message become spaces), after whatever stdout holds.
#include <cstdio>
#include <string>

namespace lf::host {

inline int printToolError(const char* tool, std::string message, int status) {
    for (char& c : message)
        if (c == '\n' || c == '\r')
            c = ' ';
    std::fflush(stdout);
    std::fprintf(stderr, "%s: error: %s\n", tool, message.c_str());
    return status;
}

} // namespace lf::host
