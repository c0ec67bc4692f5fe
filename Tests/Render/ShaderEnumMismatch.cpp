// Must not compile (CTest "shader_enum_mismatch_fails_the_build"): lf_shared.h with two dispersion metrics
// swapped, as if someone reordered the GLSL side, then the compile-time checks the build always runs
// (Render/ShaderEnumChecks.hpp, included by FocusSettings.cpp). The test passes only when the compiler
// reports the checks' message for the swapped values, so a failure for any other reason does not count.
#include "lf_shared.h"

#undef LF_METRIC_RANGE
#undef LF_METRIC_ELEMENT_RANGE
#define LF_METRIC_RANGE 2
#define LF_METRIC_ELEMENT_RANGE 1

#include "Render/ShaderEnumChecks.hpp"
