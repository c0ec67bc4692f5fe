#pragma once
// A glTF 2.0 scene as the rasteriser and the capture need it: triangle meshes with positions, normals and
// texture coordinates, metallic-roughness materials, decoded textures, the node hierarchy (so animations can
// move cameras and meshes), cameras and the light field placements of the LF_light_field extension.
// Plain data; GltfLoader fills it, SceneAnimation evaluates it at a time.
#include "Core/Image.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lf::scene {

struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
};

struct Primitive {
    std::uint32_t firstIndex = 0; // into Scene::indices
    std::uint32_t indexCount = 0;
    std::int32_t vertexOffset = 0; // into Scene::vertices
    int material = -1;             // -1: the glTF default material
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
};

enum class AlphaMode { Opaque, Mask, Blend };

struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    int baseColorTexture = -1; // index into Scene::textures
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    glm::vec3 emissiveFactor{0.0f};
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
};

struct Texture {
    int image = -1; // index into Scene::images
    bool nearest = false;
    bool clampToEdge = false; // glTF default is REPEAT
};

// A node's local transform: either TRS (animatable) or a fixed matrix.
struct Node {
    std::string name;
    int parent = -1;
    std::vector<int> children;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    std::optional<glm::mat4> matrix;
    int mesh = -1;
    int camera = -1;
    int lightField = -1; // index into Scene::lightFields
};

struct PerspectiveCamera {
    std::string name;
    float yfov = 0.8f;                // radians
    std::optional<float> aspectRatio; // width / height; the output's when absent
    float znear = 0.1f;
    std::optional<float> zfar; // infinite projection when absent
};

enum class Interpolation { Linear, Step };
enum class AnimatedPath { Translation, Rotation, Scale };

struct AnimationChannel {
    int node = -1;
    AnimatedPath path = AnimatedPath::Translation;
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;      // seconds, increasing
    std::vector<glm::vec4> values; // xyz (translation, scale) or xyzw quaternion (rotation)
};

struct Animation {
    std::string name;
    std::vector<AnimationChannel> channels;
    float duration() const;
};

enum class ProxyKind { Window, Box };
enum class FocusMode { Live, Precomputed, Hybrid };

// Where a placement's light field was captured (LF_light_field.source): the glTF scene and the capture's
// asset frame in that scene's world, so an evaluation can rasterise the truth where the light field is drawn.
struct CapturedSource {
    std::filesystem::path scene;                  // resolved against the glTF file's folder
    glm::mat4 assetToScene{1.0f};                 // rigid; capture.json's asset_to_world
    std::optional<std::filesystem::path> capture; // the capture's folder (capture.json, depth/), resolved
};

// LF_light_field on a node (docs/gltf-extension.md): a light field asset drawn on a proxy in the node's
// frame. The proxy's window lies on the node's z = 0 plane, centred on its origin; a box extends to -depth.
struct LightFieldPlacement {
    int node = -1;
    std::filesystem::path asset; // resolved against the glTF file's folder
    ProxyKind proxy = ProxyKind::Window;
    glm::vec2 size{1.0f}; // window width and height, metres (node units)
    float depth = 0.0f;   // box depth; 0 for a window
    FocusMode focus = FocusMode::Live;
    std::map<std::string, std::string> options; // renderer options, passed through as text
    std::optional<CapturedSource> source;       // what was captured, when the file says
};

struct Scene {
    std::filesystem::path source;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<ImageRGBA8> images;
    std::vector<Node> nodes;
    std::vector<int> rootNodes; // of the default scene
    std::vector<PerspectiveCamera> cameras;
    std::vector<Animation> animations;
    std::vector<LightFieldPlacement> lightFields;

    // The first node (depth first from the roots) that carries a camera, or -1.
    int firstCameraNode() const;
};

} // namespace lf::scene
