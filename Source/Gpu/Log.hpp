#pragma once
// Log sink of the GPU module. Hosts route messages into their own log; the default writes warnings and
// errors to stderr so nothing is lost when no callback is set.
#include <functional>
#include <string_view>

namespace lf::gpu {

enum class LogLevel { Debug, Info, Warning, Error };

using LogCallback = std::function<void(LogLevel, std::string_view)>;

const char* logLevelName(LogLevel level);

} // namespace lf::gpu
