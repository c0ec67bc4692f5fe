#include "Scene/GltfPreflight.hpp"

#include "Core/Error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace lf::scene {
namespace {

std::vector<char> readBytes(const std::filesystem::path& file) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
        fail(Errc::BadAsset, "no such file");
    std::ifstream stream(file, std::ios::binary);
    if (!stream)
        fail(Errc::BadAsset, "cannot open the file for reading");
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

std::uint32_t readU32(const std::vector<char>& bytes, std::size_t offset) {
    std::uint32_t value = 0;
    std::memcpy(&value, bytes.data() + offset, 4);
    return value;
}

// The JSON chunk of a .glb (glTF 2.0 §4.4).
std::string glbJson(const std::vector<char>& bytes) {
    if (bytes.size() < 20)
        fail(Errc::BadAsset, "GLB header: the file is ", bytes.size(),
             " bytes, shorter than a header and a chunk header");
    const std::uint32_t version = readU32(bytes, 4);
    if (version != 2)
        fail(Errc::BadAsset, "GLB header: version ", version, " is not 2");
    const std::uint32_t length = readU32(bytes, 12);
    const std::uint32_t type = readU32(bytes, 16);
    if (type != 0x4E4F534Au)
        fail(Errc::BadAsset, "GLB chunk 0: the first chunk is not JSON");
    if (20ull + length > bytes.size())
        fail(Errc::BadAsset, "GLB chunk 0: length ", length, " runs past the end of the ", bytes.size(),
             "-byte file");
    return {bytes.data() + 20, length};
}

std::string urlDecode(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size()) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

void checkExternalFiles(const nlohmann::json& root, const char* array, const std::filesystem::path& folder) {
    const auto it = root.find(array);
    if (it == root.end() || !it->is_array())
        return;
    for (std::size_t i = 0; i < it->size(); ++i) {
        const nlohmann::json& item = (*it)[i];
        if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string())
            continue;
        const std::string uri = item["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0)
            continue;
        std::error_code error;
        const std::filesystem::path path = folder / urlDecode(uri);
        if (!std::filesystem::is_regular_file(path, error))
            fail(Errc::BadAsset, array, "[", i, "].uri: '", uri, "': file not found (looked for ",
                 path.string(), ")");
    }
}

} // namespace

bool preflightGltf(const std::filesystem::path& file, const std::vector<std::string>& supportedRequired) {
    const std::vector<char> bytes = readBytes(file);
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    const std::string text = binary ? glbJson(bytes) : std::string(bytes.begin(), bytes.end());
    nlohmann::json root;
    try {
        root = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& error) {
        fail(Errc::BadAsset, "not valid JSON: ", error.what());
    }
    if (!root.is_object())
        fail(Errc::BadAsset, "the top level is not a JSON object");
    const auto asset = root.find("asset");
    if (asset == root.end() || !asset->is_object() || !asset->contains("version"))
        fail(Errc::BadAsset, "asset.version: required field is missing");
    const nlohmann::json& version = (*asset)["version"];
    if (!version.is_string() || version.get<std::string>().rfind("2.", 0) != 0)
        fail(Errc::BadAsset, "asset.version: ", version.dump(), " is not a glTF 2.x version");
    if (const auto required = root.find("extensionsRequired");
        required != root.end() && required->is_array()) {
        for (std::size_t i = 0; i < required->size(); ++i) {
            const std::string name = (*required)[i].is_string() ? (*required)[i].get<std::string>() : "?";
            if (std::find(supportedRequired.begin(), supportedRequired.end(), name) ==
                supportedRequired.end()) {
                std::string known;
                for (const std::string& s : supportedRequired)
                    known += (known.empty() ? "" : ", ") + s;
                fail(Errc::Unsupported, "extensionsRequired[", i, "]: '", name,
                     "' is not supported (supported: ", known, ")");
            }
        }
    }
    checkExternalFiles(root, "buffers", file.parent_path());
    checkExternalFiles(root, "images", file.parent_path());
    return binary;
}

} // namespace lf::scene
