#include "Scene/GltfAccessors.hpp"

#include "Core/Error.hpp"

#include <cstring>

namespace lf::scene::gltf {
namespace {

int componentCount(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
        return 4;
    default:
        return 0; // matrices are not used by meshes or animations of this loader
    }
}

int componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

// One element's components as raw bytes, after checking the whole accessor fits its buffer.
struct AccessorView {
    const std::uint8_t* data = nullptr;
    std::size_t stride = 0;
    std::size_t count = 0;
    int components = 0;
    int componentType = 0;
    bool normalized = false;
};

AccessorView viewOf(const tinygltf::Model& model, int index, const std::string& usage) {
    const std::string name = "accessors[" + std::to_string(index) + "] (" + usage + ")";
    if (index < 0 || std::size_t(index) >= model.accessors.size())
        fail(Errc::BadAsset, usage, ": accessor index ", index, " does not exist (the file has ",
             model.accessors.size(), ")");
    const tinygltf::Accessor& accessor = model.accessors[std::size_t(index)];
    if (accessor.sparse.isSparse)
        fail(Errc::Unsupported, name, ": sparse accessors are not supported");
    AccessorView view;
    view.components = componentCount(accessor.type);
    view.componentType = accessor.componentType;
    view.normalized = accessor.normalized;
    view.count = accessor.count;
    const int size = componentSize(accessor.componentType);
    if (view.components == 0 || size == 0)
        fail(Errc::BadAsset, name, ": type ", accessor.type, " / componentType ", accessor.componentType,
             " is not a scalar or vector of a glTF component type");
    if (accessor.bufferView < 0 || std::size_t(accessor.bufferView) >= model.bufferViews.size())
        fail(Errc::BadAsset, name, ".bufferView ", accessor.bufferView, " does not exist");
    const tinygltf::BufferView& bufferView = model.bufferViews[std::size_t(accessor.bufferView)];
    if (bufferView.buffer < 0 || std::size_t(bufferView.buffer) >= model.buffers.size())
        fail(Errc::BadAsset, "bufferViews[", accessor.bufferView, "].buffer ", bufferView.buffer,
             " does not exist");
    const tinygltf::Buffer& buffer = model.buffers[std::size_t(bufferView.buffer)];
    const std::size_t elementSize = std::size_t(view.components) * std::size_t(size);
    view.stride = bufferView.byteStride ? bufferView.byteStride : elementSize;
    const std::size_t begin = bufferView.byteOffset + accessor.byteOffset;
    const std::size_t end = view.count == 0 ? begin : begin + view.stride * (view.count - 1) + elementSize;
    if (bufferView.byteOffset + bufferView.byteLength > buffer.data.size() ||
        end > bufferView.byteOffset + bufferView.byteLength)
        fail(Errc::BadAsset, name, ": reads bytes ", begin, "..", end, " beyond bufferViews[",
             accessor.bufferView, "] (", bufferView.byteLength, " bytes at ", bufferView.byteOffset,
             " in buffers[", bufferView.buffer, "] of ", buffer.data.size(), " bytes)");
    view.data = buffer.data.data() + begin;
    return view;
}

template <typename T>
T load(const std::uint8_t* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    return value;
}

float component(const AccessorView& view, const std::uint8_t* p) {
    switch (view.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        const float v = float(load<std::uint8_t>(p));
        return view.normalized ? v / 255.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const float v = float(load<std::uint16_t>(p));
        return view.normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const float v = float(load<std::int8_t>(p));
        return view.normalized ? glm::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const float v = float(load<std::int16_t>(p));
        return view.normalized ? glm::max(v / 32767.0f, -1.0f) : v;
    }
    default:
        return float(load<std::uint32_t>(p));
    }
}

} // namespace

std::vector<glm::vec4> readFloats(const tinygltf::Model& model, int accessor, int components,
                                  const std::string& usage) {
    const AccessorView view = viewOf(model, accessor, usage);
    if (view.components != components)
        fail(Errc::BadAsset, "accessors[", accessor, "] (", usage, "): has ", view.components,
             " components, expected ", components);
    const std::size_t size = std::size_t(componentSize(view.componentType));
    std::vector<glm::vec4> values(view.count, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    for (std::size_t i = 0; i < view.count; ++i) {
        const std::uint8_t* element = view.data + i * view.stride;
        for (int c = 0; c < view.components; ++c)
            values[i][c] = component(view, element + std::size_t(c) * size);
    }
    return values;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int accessor, const std::string& usage) {
    const AccessorView view = viewOf(model, accessor, usage);
    if (view.components != 1 || view.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
        view.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
        view.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
        fail(Errc::BadAsset, "accessors[", accessor, "] (", usage,
             "): indices must be unsigned integer scalars");
    std::vector<std::uint32_t> indices(view.count);
    for (std::size_t i = 0; i < view.count; ++i) {
        const std::uint8_t* p = view.data + i * view.stride;
        switch (view.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            indices[i] = load<std::uint8_t>(p);
            break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            indices[i] = load<std::uint16_t>(p);
            break;
        default:
            indices[i] = load<std::uint32_t>(p);
            break;
        }
    }
    return indices;
}

} // namespace lf::scene::gltf
