#pragma once
// How every GPU test gets its device: the CPU device (lavapipe) with validation on, unless LF_DEVICE says
// otherwise. Tests end with requireNoValidationErrors so a validation error fails the test that caused it.
#include "Gpu/Context.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

namespace lf::test {

inline gpu::ContextOptions testContextOptions() {
    gpu::ContextOptions options;
    options.device = gpu::DevicePreference::Cpu;
    options.validation = true;
    options.applicationName = "lf_tests_gpu";
    options.log = [](gpu::LogLevel level, std::string_view message) {
        if (level >= gpu::LogLevel::Warning)
            std::fprintf(stderr, "[%s] %.*s\n", gpu::logLevelName(level), static_cast<int>(message.size()),
                         message.data());
    };
    return options;
}

inline void requireNoValidationErrors(const gpu::Context& context) {
    REQUIRE(context.validationEnabled());
    REQUIRE(context.validationErrorCount() == 0);
    REQUIRE(context.validationWarningCount() == 0); // any validation message fails the test
}

} // namespace lf::test
