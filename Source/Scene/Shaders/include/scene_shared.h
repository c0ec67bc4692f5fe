// Structs shared by the scene rasteriser's shaders and the C++ that fills them (std140 / std430 layouts:
// only vec4 and mat4 members, so both sides agree without padding rules).
#ifndef LF_SCENE_SHARED_H
#define LF_SCENE_SHARED_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
namespace lf::scene::shader {
using uint = std::uint32_t;
using vec4 = glm::vec4;
using mat4 = glm::mat4;
#define LF_SCENE_ASSERT_SIZE(type, size) static_assert(sizeof(type) == (size), #type " layout drifted from GLSL");
#else
#define LF_SCENE_ASSERT_SIZE(type, size)
#endif

#define LF_ALPHA_OPAQUE 0.0
#define LF_ALPHA_MASK 1.0

// Uniform buffer, set 0 binding 0.
struct SceneFrame {
    mat4 viewProjection;
    mat4 view;
    vec4 cameraPosition; // xyz world
    vec4 lightDirection; // xyz world, towards the light
    vec4 lightColour;    // rgb
    vec4 ambient;        // rgb
    vec4 skyColour;      // rgb: the environment seen by reflections above the horizon
    vec4 groundColour;   // rgb: below it
};
LF_SCENE_ASSERT_SIZE(SceneFrame, 224)

// Storage buffer, set 0 binding 1: one per drawn primitive instance.
struct SceneDraw {
    mat4 model;
    mat4 normalMatrix; // inverse transpose of the model's upper 3x3, in a mat4
};
LF_SCENE_ASSERT_SIZE(SceneDraw, 128)

// Storage buffer, set 0 binding 2: one per material.
struct SceneMaterial {
    vec4 baseColour;
    vec4 parameters; // x metallic, y roughness, z alpha cutoff, w alpha mode (LF_ALPHA_*)
    vec4 emissive;   // rgb
};
LF_SCENE_ASSERT_SIZE(SceneMaterial, 48)

struct ScenePush {
    uint draw;
    uint material;
};
LF_SCENE_ASSERT_SIZE(ScenePush, 8)

#ifdef __cplusplus
} // namespace lf::scene::shader
#endif
#endif
