#pragma once
// LF_ASSERT(condition, message parts...): a programmer error inside the library, a broken invariant that no
// input can cause. Active when the build defines LF_ASSERTIONS=1 — the CMake option LF_ASSERTIONS, on by
// default in Debug builds and in every build that builds the tests (LF_BUILD_TESTS), so the test suite always
// runs with them; a release build without tests compiles them out and does not evaluate the condition.
// A failed assertion throws lf::Error(Errc::Internal, ...) rather than aborting: a test sees it, and a host
// on the C ABI gets LF_ERROR_INTERNAL and a message naming the file and line, never a crash.
#include "Core/Error.hpp"

#include <string>
#include <string_view>

namespace lf {

[[noreturn]] inline void assertionFailed(const char* condition, std::string_view file, int line,
                                         const std::string& message) {
    // The path below Source/ or Plugin/ is enough to find the line.
    for (std::string_view root : {"/Source/", "/Plugin/"})
        if (const std::size_t at = file.rfind(root); at != std::string_view::npos)
            file.remove_prefix(at + 1);
    throw Error(Errc::Internal, concat("internal error: ", message, " (assertion '", condition,
                                       "' failed at ", file, ":", line, ")"));
}

} // namespace lf

#if LF_ASSERTIONS
#define LF_ASSERT(condition, ...)                                                                            \
    ((condition) ? void(0) : ::lf::assertionFailed(#condition, __FILE__, __LINE__, ::lf::concat(__VA_ARGS__)))
#else
#define LF_ASSERT(condition, ...) ((void)sizeof(condition))
#endif
