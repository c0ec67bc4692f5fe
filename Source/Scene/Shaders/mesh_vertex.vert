#version 450
#extension GL_GOOGLE_include_directive : require
// Scene rasteriser, vertex stage: world-space position, normal and texture coordinate per vertex.
#include "scene_shared.h"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

layout(std140, set = 0, binding = 0) uniform Frame { SceneFrame frame; };
layout(std430, set = 0, binding = 1) readonly buffer Draws { SceneDraw draws[]; };
layout(push_constant) uniform Push { ScenePush push; };

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 uv;

void main() {
    SceneDraw draw = draws[push.draw];
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    worldNormal = mat3(draw.normalMatrix) * inNormal;
    uv = inUv;
    gl_Position = frame.viewProjection * world;
}
