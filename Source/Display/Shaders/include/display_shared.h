// Structs and constants shared by the display passes' GLSL and the C++ that feeds them (and the CPU
// reference, which reads the same constants so both do the same float arithmetic). Include from GLSL (after
// #version) or from C++.
#ifndef LF_DISPLAY_SHARED_H
#define LF_DISPLAY_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace lf::display::shader {
using uint = std::uint32_t;
using vec2 = glm::vec2;
using ivec2 = glm::ivec2;
#endif

#define LF_DISPLAY_GROUP 8

// interleave.comp: one thread per panel pixel; thesis Eq. 4.3 with the constants of DESIGN §7
// (Display/Calibration.hpp). Every float is computed on the CPU once, so the GPU pass and the CPU reference
// (Display/Interleave.cpp) start from the same bits.
struct InterleavePush {
    ivec2 screenSize;  // panel px
    ivec2 tileSize;    // quilt tile px
    ivec2 quiltSize;   // quilt px (tile rows are counted up from its bottom edge)
    int columns;       // quilt columns
    int views;         // N
    vec2 invScreen;    // 1 / screenSize
    float pitch;       // p
    float tilt;        // t
    float subpixel;    // s
    float centre;      // c
    vec2 frameScale;   // letterbox: view coordinate = panel coordinate * frameScale + frameOffset
    vec2 frameOffset;
    uint bgr;          // 1: the panel's subpixels are B, G, R from left to right
    uint padding;
};

#ifdef __cplusplus
static_assert(sizeof(InterleavePush) == 80, "InterleavePush layout drifted from GLSL");
} // namespace lf::display::shader
#endif

#endif
