#pragma once
// Writing glTF 2.0 files from code: the generated demo content and the loader tests use it. Three layouts:
// .gltf with an external .bin and PNG files, .gltf with everything in data URIs, and a binary .glb.
#include "Core/Image.hpp"
#include "Scene/SceneModel.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lf::scene {

enum class GltfLayout { External, Embedded, Binary };

struct MaterialDesc {
    std::string name;
    glm::vec4 baseColor{1.0f};
    int baseColorTexture = -1;
    float metallic = 0.0f;
    float roughness = 1.0f;
    glm::vec3 emissive{0.0f};
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
};

struct NodeDesc {
    std::string name;
    int mesh = -1;
    int camera = -1;
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 scale{1.0f};
    std::vector<int> children;
    nlohmann::json extensions; // null or an object
};

class GltfBuilder {
public:
    int addImage(ImageRGBA8 image, std::string name);
    int addTexture(int image, bool nearest = false, bool clampToEdge = false);
    int addMaterial(const MaterialDesc& material);
    int addMesh(const std::string& name, const std::vector<Vertex>& vertices,
                const std::vector<std::uint32_t>& indices, int material);
    int addCamera(float yfov, float znear, std::optional<float> zfar = {}, std::optional<float> aspect = {});
    int addNode(const NodeDesc& node);
    void addRoot(int node) { roots_.push_back(node); }
    // A LINEAR sampler on one node's translation (vec3 values) or rotation (quaternions as xyzw). Calls with
    // the same name add channels to one animation.
    void addAnimation(const std::string& name, int node, AnimatedPath path, const std::vector<float>& times,
                      const std::vector<glm::vec4>& values);
    void requireExtension(const std::string& name);
    void useExtension(const std::string& name);

    // The glTF JSON with buffers and images named for `layout` (for tests that edit it before writing).
    nlohmann::json document(GltfLayout layout, const std::string& baseName) const;
    // Writes `file` (and beside it <stem>.bin and <stem>_imageN.png for the external layout).
    void write(const std::filesystem::path& file, GltfLayout layout) const;

private:
    int addBufferView(const void* data, std::size_t bytes, int target);
    int addAccessor(int bufferView, int componentType, std::size_t count, const std::string& type,
                    const nlohmann::json& min = nullptr, const nlohmann::json& max = nullptr);

    std::vector<std::uint8_t> bin_;
    nlohmann::json bufferViews_ = nlohmann::json::array();
    nlohmann::json accessors_ = nlohmann::json::array();
    nlohmann::json meshes_ = nlohmann::json::array();
    nlohmann::json materials_ = nlohmann::json::array();
    nlohmann::json textures_ = nlohmann::json::array();
    nlohmann::json samplers_ = nlohmann::json::array();
    nlohmann::json cameras_ = nlohmann::json::array();
    nlohmann::json nodes_ = nlohmann::json::array();
    nlohmann::json animations_ = nlohmann::json::array();
    std::vector<std::pair<std::string, std::vector<std::uint8_t>>> images_; // name, PNG bytes
    std::vector<int> roots_;
    std::vector<std::string> extensionsUsed_;
    std::vector<std::string> extensionsRequired_;
};

// PNG bytes of an image (stb_image_write).
std::vector<std::uint8_t> encodePng(const ImageRGBA8& image);

} // namespace lf::scene
