#include "Scene/GltfLoader.hpp"

#include "Core/Error.hpp"
#include "Scene/GltfAccessors.hpp"
#include "Scene/GltfPreflight.hpp"
#include "Scene/LightFieldExtension.hpp"

#include <nlohmann/json.hpp>
#include <stb_image.h>
#include <tiny_gltf.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstring>

namespace lf::scene {
namespace {

std::string at(const char* array, std::size_t index) {
    return std::string(array) + "[" + std::to_string(index) + "]";
}

// tinygltf's image callback: decode any PNG/JPEG to 8-bit RGBA with stb_image.
bool decodeImage(tinygltf::Image* image, const int index, std::string* error, std::string*, int, int,
                 const unsigned char* bytes, int size, void*) {
    int width = 0;
    int height = 0;
    int channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(bytes, size, &width, &height, &channels, 4);
    if (!pixels) {
        *error += "images[" + std::to_string(index) + "]" +
                  (image->uri.empty() ? std::string() : " (uri '" + image->uri + "')") +
                  ": cannot decode the image: " + stbi_failure_reason() + "\n";
        return false;
    }
    image->width = width;
    image->height = height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels, pixels + std::size_t(width) * std::size_t(height) * 4);
    stbi_image_free(pixels);
    return true;
}

nlohmann::json toJson(const tinygltf::Value& value) {
    if (value.IsBool())
        return value.Get<bool>();
    if (value.IsInt())
        return value.Get<int>();
    if (value.IsNumber())
        return value.GetNumberAsDouble();
    if (value.IsString())
        return value.Get<std::string>();
    if (value.IsArray()) {
        nlohmann::json array = nlohmann::json::array();
        for (std::size_t i = 0; i < value.ArrayLen(); ++i)
            array.push_back(toJson(value.Get(int(i))));
        return array;
    }
    if (value.IsObject()) {
        nlohmann::json object = nlohmann::json::object();
        for (const std::string& key : value.Keys())
            object[key] = toJson(value.Get(key));
        return object;
    }
    return nullptr;
}

glm::vec4 vec4Of(const std::vector<double>& values, glm::vec4 fallback) {
    for (std::size_t i = 0; i < std::min<std::size_t>(values.size(), 4); ++i)
        fallback[int(i)] = float(values[i]);
    return fallback;
}

void loadImagesAndTextures(const tinygltf::Model& model, Scene& scene) {
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        const tinygltf::Image& image = model.images[i];
        if (image.image.empty())
            fail(Errc::BadAsset, at("images", i),
                 image.uri.empty() ? std::string() : " (uri '" + image.uri + "')",
                 ": no image data (file not found or unreadable)");
        ImageRGBA8 pixels(image.width, image.height);
        std::memcpy(pixels.rgba.data(), image.image.data(), pixels.rgba.size());
        scene.images.push_back(std::move(pixels));
    }
    for (std::size_t i = 0; i < model.textures.size(); ++i) {
        const tinygltf::Texture& source = model.textures[i];
        Texture texture;
        if (source.source < 0 || std::size_t(source.source) >= model.images.size())
            fail(Errc::BadAsset, at("textures", i), ".source: image ", source.source, " does not exist");
        texture.image = source.source;
        if (source.sampler >= 0) {
            if (std::size_t(source.sampler) >= model.samplers.size())
                fail(Errc::BadAsset, at("textures", i), ".sampler: sampler ", source.sampler,
                     " does not exist");
            const tinygltf::Sampler& sampler = model.samplers[std::size_t(source.sampler)];
            texture.nearest = sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST;
            texture.clampToEdge = sampler.wrapS == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
        }
        scene.textures.push_back(texture);
    }
}

void loadMaterials(const tinygltf::Model& model, Scene& scene) {
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& source = model.materials[i];
        const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
        Material material;
        material.name = source.name;
        material.baseColorFactor = vec4Of(pbr.baseColorFactor, glm::vec4(1.0f));
        material.metallicFactor = float(pbr.metallicFactor);
        material.roughnessFactor = float(pbr.roughnessFactor);
        material.emissiveFactor = glm::vec3(vec4Of(source.emissiveFactor, glm::vec4(0.0f)));
        material.alphaCutoff = float(source.alphaCutoff);
        material.doubleSided = source.doubleSided;
        if (source.alphaMode == "MASK")
            material.alphaMode = AlphaMode::Mask;
        else if (source.alphaMode == "BLEND")
            material.alphaMode = AlphaMode::Blend;
        else if (source.alphaMode != "OPAQUE" && !source.alphaMode.empty())
            fail(Errc::BadAsset, at("materials", i), ".alphaMode: '", source.alphaMode,
                 "' is not OPAQUE, MASK or BLEND");
        const int texture = pbr.baseColorTexture.index;
        if (texture >= 0) {
            if (std::size_t(texture) >= model.textures.size())
                fail(Errc::BadAsset, at("materials", i),
                     ".pbrMetallicRoughness.baseColorTexture.index: texture ", texture, " does not exist");
            if (pbr.baseColorTexture.texCoord != 0)
                fail(Errc::Unsupported, at("materials", i),
                     ".pbrMetallicRoughness.baseColorTexture.texCoord: only TEXCOORD_0 "
                     "is supported");
            material.baseColorTexture = texture;
        }
        scene.materials.push_back(material);
    }
}

// Per-vertex normals from the faces around each vertex, for primitives without NORMAL.
void computeNormals(std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices) {
    std::vector<glm::vec3> sums(vertices.size(), glm::vec3(0.0f));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const glm::vec3& a = vertices[indices[t]].position;
        const glm::vec3& b = vertices[indices[t + 1]].position;
        const glm::vec3& c = vertices[indices[t + 2]].position;
        const glm::vec3 face = glm::cross(b - a, c - a);
        for (std::size_t k = 0; k < 3; ++k)
            sums[indices[t + k]] += face;
    }
    for (std::size_t i = 0; i < vertices.size(); ++i)
        vertices[i].normal = glm::length(sums[i]) > 0.0f ? glm::normalize(sums[i]) : glm::vec3(0, 0, 1);
}

void loadMeshes(const tinygltf::Model& model, Scene& scene) {
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const tinygltf::Mesh& source = model.meshes[m];
        Mesh mesh;
        mesh.name = source.name;
        for (std::size_t p = 0; p < source.primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = source.primitives[p];
            const std::string field = at("meshes", m) + "." + at("primitives", p);
            if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != -1)
                fail(Errc::Unsupported, field, ".mode: ", primitive.mode,
                     " is not supported (only 4, TRIANGLES)");
            const auto position = primitive.attributes.find("POSITION");
            if (position == primitive.attributes.end())
                fail(Errc::BadAsset, field, ".attributes.POSITION: required attribute is missing");
            const std::vector<glm::vec4> positions =
                gltf::readFloats(model, position->second, 3, field + ".attributes.POSITION");
            std::vector<Vertex> vertices(positions.size());
            for (std::size_t v = 0; v < positions.size(); ++v)
                vertices[v].position = glm::vec3(positions[v]);
            if (auto it = primitive.attributes.find("TEXCOORD_0"); it != primitive.attributes.end()) {
                const auto uvs = gltf::readFloats(model, it->second, 2, field + ".attributes.TEXCOORD_0");
                if (uvs.size() != vertices.size())
                    fail(Errc::BadAsset, field, ".attributes.TEXCOORD_0: ", uvs.size(), " values for ",
                         vertices.size(), " positions");
                for (std::size_t v = 0; v < uvs.size(); ++v)
                    vertices[v].uv = glm::vec2(uvs[v]);
            }
            std::vector<std::uint32_t> indices;
            if (primitive.indices >= 0) {
                indices = gltf::readIndices(model, primitive.indices, field + ".indices");
            } else {
                indices.resize(vertices.size());
                for (std::size_t v = 0; v < indices.size(); ++v)
                    indices[v] = std::uint32_t(v);
            }
            for (std::uint32_t index : indices)
                if (index >= vertices.size())
                    fail(Errc::BadAsset, field, ".indices: index ", index, " beyond the ", vertices.size(),
                         " vertices");
            if (auto it = primitive.attributes.find("NORMAL"); it != primitive.attributes.end()) {
                const auto normals = gltf::readFloats(model, it->second, 3, field + ".attributes.NORMAL");
                if (normals.size() != vertices.size())
                    fail(Errc::BadAsset, field, ".attributes.NORMAL: ", normals.size(), " values for ",
                         vertices.size(), " positions");
                for (std::size_t v = 0; v < normals.size(); ++v)
                    vertices[v].normal = glm::vec3(normals[v]);
            } else {
                computeNormals(vertices, indices);
            }
            if (primitive.material >= 0 && std::size_t(primitive.material) >= model.materials.size())
                fail(Errc::BadAsset, field, ".material: material ", primitive.material, " does not exist");
            Primitive out;
            out.firstIndex = std::uint32_t(scene.indices.size());
            out.indexCount = std::uint32_t(indices.size() - indices.size() % 3);
            out.vertexOffset = std::int32_t(scene.vertices.size());
            out.material = primitive.material;
            scene.indices.insert(scene.indices.end(), indices.begin(), indices.end());
            scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
            mesh.primitives.push_back(out);
        }
        scene.meshes.push_back(std::move(mesh));
    }
}

void loadCameras(const tinygltf::Model& model, Scene& scene) {
    for (std::size_t i = 0; i < model.cameras.size(); ++i) {
        const tinygltf::Camera& source = model.cameras[i];
        if (source.type != "perspective")
            fail(Errc::Unsupported, at("cameras", i), ".type: '", source.type,
                 "' is not supported (only perspective)");
        PerspectiveCamera camera;
        camera.name = source.name;
        camera.yfov = float(source.perspective.yfov);
        camera.znear = float(source.perspective.znear);
        if (source.perspective.aspectRatio > 0.0)
            camera.aspectRatio = float(source.perspective.aspectRatio);
        if (source.perspective.zfar > 0.0)
            camera.zfar = float(source.perspective.zfar);
        if (!(camera.yfov > 0.0f && camera.yfov < 3.1f))
            fail(Errc::BadAsset, at("cameras", i), ".perspective.yfov: ", camera.yfov,
                 " is not in (0, pi) radians");
        if (!(camera.znear > 0.0f))
            fail(Errc::BadAsset, at("cameras", i), ".perspective.znear: must be positive, got ",
                 camera.znear);
        scene.cameras.push_back(camera);
    }
}

void loadNodes(const tinygltf::Model& model, Scene& scene) {
    scene.nodes.resize(model.nodes.size());
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const tinygltf::Node& source = model.nodes[i];
        Node& node = scene.nodes[i];
        node.name = source.name;
        if (source.matrix.size() == 16) {
            glm::mat4 matrix;
            for (int k = 0; k < 16; ++k)
                glm::value_ptr(matrix)[k] = float(source.matrix[std::size_t(k)]);
            node.matrix = matrix;
        }
        if (source.translation.size() == 3)
            node.translation = glm::vec3(vec4Of(source.translation, glm::vec4(0.0f)));
        if (source.scale.size() == 3)
            node.scale = glm::vec3(vec4Of(source.scale, glm::vec4(1.0f)));
        if (source.rotation.size() == 4) {
            const glm::vec4 q = vec4Of(source.rotation, glm::vec4(0, 0, 0, 1));
            node.rotation = glm::normalize(glm::quat(q.w, q.x, q.y, q.z));
        }
        if (source.mesh >= int(model.meshes.size()))
            fail(Errc::BadAsset, at("nodes", i), ".mesh: mesh ", source.mesh, " does not exist");
        if (source.camera >= int(model.cameras.size()))
            fail(Errc::BadAsset, at("nodes", i), ".camera: camera ", source.camera, " does not exist");
        node.mesh = source.mesh;
        node.camera = source.camera;
        for (int child : source.children) {
            if (child < 0 || std::size_t(child) >= model.nodes.size())
                fail(Errc::BadAsset, at("nodes", i), ".children: node ", child, " does not exist");
            if (scene.nodes[std::size_t(child)].parent >= 0 || std::size_t(child) == i)
                fail(Errc::BadAsset, at("nodes", i), ".children: node ", child,
                     " has two parents or is its own child");
            scene.nodes[std::size_t(child)].parent = int(i);
            node.children.push_back(child);
        }
        if (auto it = source.extensions.find(kLightFieldExtension); it != source.extensions.end()) {
            LightFieldPlacement placement = parseLightFieldExtension(
                toJson(it->second), at("nodes", i) + ".extensions." + kLightFieldExtension,
                scene.source.parent_path());
            placement.node = int(i);
            node.lightField = int(scene.lightFields.size());
            scene.lightFields.push_back(std::move(placement));
        }
    }
    const int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (std::size_t(sceneIndex) < model.scenes.size()) {
        for (int root : model.scenes[std::size_t(sceneIndex)].nodes) {
            if (root < 0 || std::size_t(root) >= model.nodes.size())
                fail(Errc::BadAsset, at("scenes", std::size_t(sceneIndex)), ".nodes: node ", root,
                     " does not exist");
            scene.rootNodes.push_back(root);
        }
    } else {
        for (std::size_t i = 0; i < scene.nodes.size(); ++i)
            if (scene.nodes[i].parent < 0)
                scene.rootNodes.push_back(int(i));
    }
}

void loadAnimations(const tinygltf::Model& model, Scene& scene) {
    for (std::size_t a = 0; a < model.animations.size(); ++a) {
        const tinygltf::Animation& source = model.animations[a];
        Animation animation;
        animation.name = source.name;
        for (std::size_t c = 0; c < source.channels.size(); ++c) {
            const tinygltf::AnimationChannel& channel = source.channels[c];
            const std::string field = at("animations", a) + "." + at("channels", c);
            if (channel.target_path == "weights")
                continue; // morph targets are not rendered
            AnimationChannel out;
            if (channel.target_path == "translation")
                out.path = AnimatedPath::Translation;
            else if (channel.target_path == "rotation")
                out.path = AnimatedPath::Rotation;
            else if (channel.target_path == "scale")
                out.path = AnimatedPath::Scale;
            else
                fail(Errc::Unsupported, field, ".target.path: '", channel.target_path, "' is not supported");
            if (channel.target_node < 0 || std::size_t(channel.target_node) >= model.nodes.size())
                fail(Errc::BadAsset, field, ".target.node: node ", channel.target_node, " does not exist");
            if (channel.sampler < 0 || std::size_t(channel.sampler) >= source.samplers.size())
                fail(Errc::BadAsset, field, ".sampler: sampler ", channel.sampler, " does not exist");
            if (scene.nodes[std::size_t(channel.target_node)].matrix)
                fail(Errc::BadAsset, field, ".target.node: node ", channel.target_node,
                     " has a matrix and cannot be animated");
            const tinygltf::AnimationSampler& sampler = source.samplers[std::size_t(channel.sampler)];
            const std::string samplerField =
                at("animations", a) + "." + at("samplers", std::size_t(channel.sampler));
            out.node = channel.target_node;
            const bool cubic = sampler.interpolation == "CUBICSPLINE";
            if (sampler.interpolation == "STEP")
                out.interpolation = Interpolation::Step;
            else if (sampler.interpolation != "LINEAR" && !cubic && !sampler.interpolation.empty())
                fail(Errc::BadAsset, samplerField, ".interpolation: '", sampler.interpolation,
                     "' is not LINEAR, STEP or CUBICSPLINE");
            for (const glm::vec4& t : gltf::readFloats(model, sampler.input, 1, samplerField + ".input"))
                out.times.push_back(t.x);
            if (!std::is_sorted(out.times.begin(), out.times.end()))
                fail(Errc::BadAsset, samplerField, ".input: key times must increase");
            const int components = out.path == AnimatedPath::Rotation ? 4 : 3;
            std::vector<glm::vec4> values =
                gltf::readFloats(model, sampler.output, components, samplerField + ".output");
            if (cubic) {
                // Keep the key values (the middle of each in-tangent, value, out-tangent triple) and
                // interpolate linearly between them: the curve passes through the same keys.
                std::vector<glm::vec4> keys;
                for (std::size_t k = 1; k < values.size(); k += 3)
                    keys.push_back(values[k]);
                values = std::move(keys);
            }
            if (values.size() != out.times.size())
                fail(Errc::BadAsset, samplerField, ".output: ", values.size(), " values for ",
                     out.times.size(), " key times");
            out.values = std::move(values);
            animation.channels.push_back(std::move(out));
        }
        scene.animations.push_back(std::move(animation));
    }
}

} // namespace

const std::vector<std::string>& supportedRequiredExtensions() {
    static const std::vector<std::string> extensions{kLightFieldExtension};
    return extensions;
}

Scene loadGltf(const std::filesystem::path& file) {
    try {
        const bool binary = preflightGltf(file, supportedRequiredExtensions());
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(decodeImage, nullptr);
        tinygltf::Model model;
        std::string error;
        std::string warning;
        const bool loaded = binary ? loader.LoadBinaryFromFile(&model, &error, &warning, file.string())
                                   : loader.LoadASCIIFromFile(&model, &error, &warning, file.string());
        if (!loaded || !error.empty()) {
            while (!error.empty() && (error.back() == '\n' || error.back() == '\r'))
                error.pop_back();
            fail(Errc::BadAsset, error.empty() ? std::string("tinygltf could not parse the file") : error);
        }
        Scene scene;
        scene.source = file;
        loadImagesAndTextures(model, scene);
        loadMaterials(model, scene);
        loadMeshes(model, scene);
        loadCameras(model, scene);
        loadNodes(model, scene);
        loadAnimations(model, scene);
        return scene;
    } catch (const Error& error) {
        fail(error.category(), file.string(), ": ", error.what());
    }
}

} // namespace lf::scene
