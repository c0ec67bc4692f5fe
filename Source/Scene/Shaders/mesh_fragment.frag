#version 450
#extension GL_GOOGLE_include_directive : require
// Scene rasteriser, fragment stage: metallic-roughness base colour lit by one directional light, ambient
// light and a two-colour environment seen in reflections (so metals look reflective without an IBL), alpha
// mask, and a second output with the world position and view depth (capture distance estimate, depth maps).
#include "scene_shared.h"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 uv;

layout(std140, set = 0, binding = 0) uniform Frame { SceneFrame frame; };
layout(std430, set = 0, binding = 2) readonly buffer Materials { SceneMaterial materials[]; };
layout(set = 1, binding = 0) uniform sampler2D baseColourTexture;
layout(push_constant) uniform Push { ScenePush push; };

layout(location = 0) out vec4 outColour;
layout(location = 1) out vec4 outPosition;

void main() {
    SceneMaterial material = materials[push.material];
    vec4 base = material.baseColour * texture(baseColourTexture, uv);
    if (material.parameters.w == LF_ALPHA_MASK && base.a < material.parameters.z)
        discard;

    vec3 n = normalize(worldNormal);
    if (!gl_FrontFacing)
        n = -n; // double-sided materials light their back faces too
    vec3 v = normalize(frame.cameraPosition.xyz - worldPosition);
    vec3 l = normalize(frame.lightDirection.xyz);
    float metallic = clamp(material.parameters.x, 0.0, 1.0);
    float roughness = clamp(material.parameters.y, 0.05, 1.0);

    vec3 diffuseColour = base.rgb * (1.0 - metallic);
    vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
    float nl = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    float shininess = 2.0 / (roughness * roughness * roughness * roughness) - 2.0;
    float specular = pow(max(dot(n, h), 0.0), max(shininess, 1.0)) * (shininess + 8.0) / 25.13274;
    vec3 r = reflect(-v, n);
    vec3 environment = mix(frame.groundColour.rgb, frame.skyColour.rgb, smoothstep(-0.2, 0.2, r.y));
    float gloss = 1.0 - roughness;

    vec3 colour = diffuseColour * (frame.ambient.rgb + frame.lightColour.rgb * nl) +
                  f0 * (frame.lightColour.rgb * specular * nl + environment * gloss) + material.emissive.rgb;
    outColour = vec4(colour, 1.0);
    outPosition = vec4(worldPosition, -(frame.view * vec4(worldPosition, 1.0)).z);
}
