#pragma once
// The library's errors (docs/errors.md): three tiers, as in Falcor.
//   - Bad input and failures the caller can meet at run time throw lf::Error with a message that names the
//     problem (file, field, value) and a category chosen where it is thrown, so an engine can tell a lost
//     device from a bad option: fail(Errc::BadAsset, "view ", c, ",", r, " is missing").
//   - Programmer errors inside the library (broken invariants) are LF_ASSERT (Core/Assert.hpp).
//   - Where failure is expected, functions return it (std::optional, a count, a bool).
// Nothing in the library aborts; the C ABI turns the category into its lf_result in one place.
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace lf {

enum class Errc {
    InvalidArgument, // a value given by the caller is out of range or inconsistent (options, settings, sizes)
    BadAsset,        // a file or stream is missing, unreadable, malformed or truncated, or cannot be written
    OutOfMemory,     // host or device memory, or a fixed budget of the library, ran out
    DeviceLost,      // the Vulkan device was lost or failed in a way the library cannot recover from
    Unsupported,     // valid, but this build, device, driver or codec cannot do it
    Internal,        // a broken invariant of the library: a bug (failed LF_ASSERT, unexpected Vulkan result)
};

// "invalid argument", "bad asset", ... (for messages and logs).
inline const char* errcName(Errc category) {
    switch (category) {
    case Errc::InvalidArgument:
        return "invalid argument";
    case Errc::BadAsset:
        return "bad asset";
    case Errc::OutOfMemory:
        return "out of memory";
    case Errc::DeviceLost:
        return "device lost";
    case Errc::Unsupported:
        return "unsupported";
    case Errc::Internal:
        return "internal";
    }
    return "unknown";
}

class Error : public std::runtime_error {
public:
    Error(Errc category, const std::string& message) : std::runtime_error(message), category_(category) {}
    Errc category() const noexcept { return category_; }

private:
    Errc category_;
};

// Builds a message from any streamable parts: concat("view ", c, ",", r, " is missing").
template <typename... Parts>
std::string concat(Parts&&... parts) {
    std::ostringstream stream;
    (stream << ... << std::forward<Parts>(parts));
    return stream.str();
}

template <typename... Parts>
[[noreturn]] void fail(Errc category, Parts&&... parts) {
    throw Error(category, concat(std::forward<Parts>(parts)...));
}

} // namespace lf
