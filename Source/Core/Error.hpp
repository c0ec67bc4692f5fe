#pragma once
// Error handling for bad input: the library throws lf::Error with a message that names the problem
// (file, field, value). Programmer errors are asserts; nothing in the library aborts on bad input.
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace lf {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Builds a message from any streamable parts: fail("view ", c, ",", r, " is missing").
template <typename... Parts>
std::string concat(Parts&&... parts) {
    std::ostringstream stream;
    (stream << ... << std::forward<Parts>(parts));
    return stream.str();
}

template <typename... Parts>
[[noreturn]] void fail(Parts&&... parts) {
    throw Error(concat(std::forward<Parts>(parts)...));
}

} // namespace lf
