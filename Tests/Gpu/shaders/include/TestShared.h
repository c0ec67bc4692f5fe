// Shared by the GPU tests' GLSL and C++: the push-constant blocks, laid out identically in both (only 32-bit
// scalars, so std430 push-constant layout and C++ layout agree without padding rules).
#ifndef LF_TEST_SHARED_H
#define LF_TEST_SHARED_H

#ifdef __cplusplus
#include <cstdint>
namespace lf::test {
using uint = std::uint32_t;
#endif

#define TEST_GROUP_SIZE 8

struct PatternPush {
    uint width;
    uint height;
    uint offset;
    float bias;
};

struct SamplePush {
    uint width;
    uint height;
    uint layer;
    uint pad;
};

#ifdef __cplusplus
} // namespace lf::test
#endif

#endif
