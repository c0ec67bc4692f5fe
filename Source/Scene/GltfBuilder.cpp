#include "Scene/GltfBuilder.hpp"

#include "Core/Error.hpp"
#include "Core/ImageIO.hpp"

#include <stb_image_write.h>

#include <algorithm>
#include <cstring>

namespace lf::scene {
namespace {

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

std::string base64(const std::vector<std::uint8_t>& bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t a = bytes[i];
        const std::uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0;
        const std::uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const std::uint32_t triple = (a << 16) | (b << 8) | c;
        out += kBase64[(triple >> 18) & 63];
        out += kBase64[(triple >> 12) & 63];
        out += i + 1 < bytes.size() ? kBase64[(triple >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kBase64[triple & 63] : '=';
    }
    return out;
}

void pad(std::vector<std::uint8_t>& bytes, std::uint8_t value) {
    while (bytes.size() % 4 != 0)
        bytes.push_back(value);
}

void appendU32(std::vector<std::uint8_t>& bytes, std::uint32_t value) {
    for (int i = 0; i < 4; ++i)
        bytes.push_back(std::uint8_t(value >> (8 * i)));
}

} // namespace

std::vector<std::uint8_t> encodePng(const ImageRGBA8& image) {
    std::vector<std::uint8_t> bytes;
    auto sink = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(context);
        const auto* begin = static_cast<const std::uint8_t*>(data);
        out->insert(out->end(), begin, begin + size);
    };
    if (!stbi_write_png_to_func(sink, &bytes, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4))
        fail(Errc::InvalidArgument, "PNG encoding of a ", image.width, "x", image.height, " image failed");
    return bytes;
}

int GltfBuilder::addBufferView(const void* data, std::size_t bytes, int target) {
    pad(bin_, 0);
    const std::size_t offset = bin_.size();
    bin_.resize(offset + bytes);
    std::memcpy(bin_.data() + offset, data, bytes);
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target)
        view["target"] = target;
    bufferViews_.push_back(view);
    return int(bufferViews_.size()) - 1;
}

int GltfBuilder::addAccessor(int bufferView, int componentType, std::size_t count, const std::string& type,
                             const nlohmann::json& min, const nlohmann::json& max) {
    nlohmann::json accessor = {
        {"bufferView", bufferView}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (!min.is_null())
        accessor["min"] = min;
    if (!max.is_null())
        accessor["max"] = max;
    accessors_.push_back(accessor);
    return int(accessors_.size()) - 1;
}

int GltfBuilder::addImage(ImageRGBA8 image, std::string name) {
    images_.emplace_back(std::move(name), encodePng(image));
    return int(images_.size()) - 1;
}

int GltfBuilder::addTexture(int image, bool nearest, bool clampToEdge) {
    const int filter = nearest ? 9728 : 9729;
    const int wrap = clampToEdge ? 33071 : 10497;
    samplers_.push_back({{"magFilter", filter}, {"minFilter", filter}, {"wrapS", wrap}, {"wrapT", wrap}});
    textures_.push_back({{"source", image}, {"sampler", int(samplers_.size()) - 1}});
    return int(textures_.size()) - 1;
}

int GltfBuilder::addMaterial(const MaterialDesc& material) {
    nlohmann::json pbr = {
        {"baseColorFactor",
         {material.baseColor.r, material.baseColor.g, material.baseColor.b, material.baseColor.a}},
        {"metallicFactor", material.metallic},
        {"roughnessFactor", material.roughness}};
    if (material.baseColorTexture >= 0)
        pbr["baseColorTexture"] = {{"index", material.baseColorTexture}};
    nlohmann::json out = {{"name", material.name}, {"pbrMetallicRoughness", pbr}};
    if (material.emissive != glm::vec3(0.0f))
        out["emissiveFactor"] = {material.emissive.r, material.emissive.g, material.emissive.b};
    if (material.alphaMode == AlphaMode::Mask) {
        out["alphaMode"] = "MASK";
        out["alphaCutoff"] = material.alphaCutoff;
    } else if (material.alphaMode == AlphaMode::Blend) {
        out["alphaMode"] = "BLEND";
    }
    if (material.doubleSided)
        out["doubleSided"] = true;
    materials_.push_back(out);
    return int(materials_.size()) - 1;
}

int GltfBuilder::addMesh(const std::string& name, const std::vector<Vertex>& vertices,
                         const std::vector<std::uint32_t>& indices, int material) {
    std::vector<float> positions, normals, uvs;
    glm::vec3 low(1e30f), high(-1e30f);
    for (const Vertex& v : vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
        uvs.insert(uvs.end(), {v.uv.x, v.uv.y});
        low = glm::min(low, v.position);
        high = glm::max(high, v.position);
    }
    const int position =
        addAccessor(addBufferView(positions.data(), positions.size() * 4, kArrayBuffer), kFloat,
                    vertices.size(), "VEC3", {low.x, low.y, low.z}, {high.x, high.y, high.z});
    const int normal = addAccessor(addBufferView(normals.data(), normals.size() * 4, kArrayBuffer), kFloat,
                                   vertices.size(), "VEC3");
    const int uv =
        addAccessor(addBufferView(uvs.data(), uvs.size() * 4, kArrayBuffer), kFloat, vertices.size(), "VEC2");
    const int index = addAccessor(addBufferView(indices.data(), indices.size() * 4, kElementArrayBuffer),
                                  kUnsignedInt, indices.size(), "SCALAR");
    nlohmann::json primitive = {
        {"attributes", {{"POSITION", position}, {"NORMAL", normal}, {"TEXCOORD_0", uv}}}, {"indices", index}};
    if (material >= 0)
        primitive["material"] = material;
    meshes_.push_back({{"name", name}, {"primitives", {primitive}}});
    return int(meshes_.size()) - 1;
}

int GltfBuilder::addCamera(float yfov, float znear, std::optional<float> zfar, std::optional<float> aspect) {
    nlohmann::json perspective = {{"yfov", yfov}, {"znear", znear}};
    if (zfar)
        perspective["zfar"] = *zfar;
    if (aspect)
        perspective["aspectRatio"] = *aspect;
    cameras_.push_back({{"type", "perspective"}, {"perspective", perspective}});
    return int(cameras_.size()) - 1;
}

int GltfBuilder::addNode(const NodeDesc& node) {
    nlohmann::json out = {{"name", node.name}};
    if (node.mesh >= 0)
        out["mesh"] = node.mesh;
    if (node.camera >= 0)
        out["camera"] = node.camera;
    if (node.translation != glm::vec3(0.0f))
        out["translation"] = {node.translation.x, node.translation.y, node.translation.z};
    if (node.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))
        out["rotation"] = {node.rotation.x, node.rotation.y, node.rotation.z, node.rotation.w};
    if (node.scale != glm::vec3(1.0f))
        out["scale"] = {node.scale.x, node.scale.y, node.scale.z};
    if (!node.children.empty())
        out["children"] = node.children;
    if (node.extensions.is_object())
        out["extensions"] = node.extensions;
    nodes_.push_back(out);
    return int(nodes_.size()) - 1;
}

void GltfBuilder::addAnimation(const std::string& name, int node, AnimatedPath path,
                               const std::vector<float>& times, const std::vector<glm::vec4>& values) {
    if (times.size() != values.size() || times.empty())
        fail(Errc::InvalidArgument, "GltfBuilder::addAnimation: ", times.size(), " times for ", values.size(),
             " values");
    const bool rotation = path == AnimatedPath::Rotation;
    std::vector<float> flat;
    for (const glm::vec4& v : values) {
        flat.insert(flat.end(), {v.x, v.y, v.z});
        if (rotation)
            flat.push_back(v.w);
    }
    const auto [low, high] = std::minmax_element(times.begin(), times.end());
    const int input = addAccessor(addBufferView(times.data(), times.size() * 4, 0), kFloat, times.size(),
                                  "SCALAR", {*low}, {*high});
    const int output = addAccessor(addBufferView(flat.data(), flat.size() * 4, 0), kFloat, values.size(),
                                   rotation ? "VEC4" : "VEC3");
    const char* target = rotation ? "rotation" : path == AnimatedPath::Scale ? "scale" : "translation";
    // Channels added under one name form one animation (played together), each with its own sampler.
    for (nlohmann::json& animation : animations_) {
        if (animation["name"] == name) {
            const int sampler = int(animation["samplers"].size());
            animation["samplers"].push_back(
                {{"input", input}, {"output", output}, {"interpolation", "LINEAR"}});
            animation["channels"].push_back(
                {{"sampler", sampler}, {"target", {{"node", node}, {"path", target}}}});
            return;
        }
    }
    animations_.push_back(
        {{"name", name},
         {"samplers", {{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", node}, {"path", target}}}}}}});
}

void GltfBuilder::requireExtension(const std::string& name) {
    useExtension(name);
    if (std::find(extensionsRequired_.begin(), extensionsRequired_.end(), name) == extensionsRequired_.end())
        extensionsRequired_.push_back(name);
}

void GltfBuilder::useExtension(const std::string& name) {
    if (std::find(extensionsUsed_.begin(), extensionsUsed_.end(), name) == extensionsUsed_.end())
        extensionsUsed_.push_back(name);
}

nlohmann::json GltfBuilder::document(GltfLayout layout, const std::string& baseName) const {
    nlohmann::json root = {{"asset", {{"version", "2.0"}, {"generator", "LightField GltfBuilder"}}}};
    std::vector<std::uint8_t> bin = bin_;
    // The binary layout stores the images in buffer views of the one buffer.
    nlohmann::json bufferViews = bufferViews_;
    nlohmann::json images = nlohmann::json::array();
    for (std::size_t i = 0; i < images_.size(); ++i) {
        const auto& [name, png] = images_[i];
        nlohmann::json image = {{"name", name}};
        if (layout == GltfLayout::Binary) {
            pad(bin, 0);
            bufferViews.push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", png.size()}});
            bin.insert(bin.end(), png.begin(), png.end());
            image["bufferView"] = bufferViews.size() - 1;
            image["mimeType"] = "image/png";
        } else if (layout == GltfLayout::Embedded) {
            image["uri"] = "data:image/png;base64," + base64(png);
        } else {
            image["uri"] = baseName + "_image" + std::to_string(i) + ".png";
        }
        images.push_back(image);
    }
    nlohmann::json buffer = {{"byteLength", bin.size()}};
    if (layout == GltfLayout::External)
        buffer["uri"] = baseName + ".bin";
    else if (layout == GltfLayout::Embedded)
        buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
    if (!bin.empty()) {
        root["buffers"] = {buffer};
        root["bufferViews"] = bufferViews;
        root["accessors"] = accessors_;
    }
    auto put = [&](const char* key, const nlohmann::json& array) {
        if (!array.empty())
            root[key] = array;
    };
    put("images", images);
    put("samplers", samplers_);
    put("textures", textures_);
    put("materials", materials_);
    put("meshes", meshes_);
    put("cameras", cameras_);
    put("nodes", nodes_);
    put("animations", animations_);
    root["scenes"] = {{{"nodes", roots_}}};
    root["scene"] = 0;
    if (!extensionsUsed_.empty())
        root["extensionsUsed"] = extensionsUsed_;
    if (!extensionsRequired_.empty())
        root["extensionsRequired"] = extensionsRequired_;
    return root;
}

void GltfBuilder::write(const std::filesystem::path& file, GltfLayout layout) const {
    const std::string stem = file.stem().string();
    const nlohmann::json root = document(layout, stem);
    const std::filesystem::path folder = file.parent_path();
    if (!folder.empty())
        std::filesystem::create_directories(folder);
    if (layout == GltfLayout::External) {
        writeFileAtomically(folder / (stem + ".bin"), bin_);
        for (std::size_t i = 0; i < images_.size(); ++i)
            writeFileAtomically(folder / (stem + "_image" + std::to_string(i) + ".png"), images_[i].second);
    }
    std::string json = root.dump(layout == GltfLayout::Binary ? -1 : 1);
    if (layout != GltfLayout::Binary) {
        writeFileAtomically(file, std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()));
        return;
    }
    // GLB (glTF 2.0 §4.4): header, JSON chunk padded with spaces, BIN chunk padded with zeros.
    std::vector<std::uint8_t> bin = bin_;
    for (const auto& image : images_) {
        pad(bin, 0);
        bin.insert(bin.end(), image.second.begin(), image.second.end());
    }
    pad(bin, 0);
    std::vector<std::uint8_t> chunk(json.begin(), json.end());
    pad(chunk, ' ');
    std::vector<std::uint8_t> out;
    appendU32(out, 0x46546C67u); // "glTF"
    appendU32(out, 2);
    appendU32(out, std::uint32_t(12 + 8 + chunk.size() + (bin.empty() ? 0 : 8 + bin.size())));
    appendU32(out, std::uint32_t(chunk.size()));
    appendU32(out, 0x4E4F534Au); // "JSON"
    out.insert(out.end(), chunk.begin(), chunk.end());
    if (!bin.empty()) {
        appendU32(out, std::uint32_t(bin.size()));
        appendU32(out, 0x004E4942u); // "BIN"
        out.insert(out.end(), bin.begin(), bin.end());
    }
    writeFileAtomically(file, out);
}

} // namespace lf::scene
