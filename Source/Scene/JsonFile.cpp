#include "Scene/JsonFile.hpp"

#include "Core/Error.hpp"

#include <fstream>

namespace lf::scene {

nlohmann::json readJsonObject(const std::filesystem::path& file, const std::string& what) {
    std::ifstream stream(file);
    if (!stream)
        fail(Errc::BadAsset, file.string(), ": cannot open ", what);
    nlohmann::json root;
    try {
        root = nlohmann::json::parse(stream);
    } catch (const nlohmann::json::exception& error) {
        fail(Errc::BadAsset, file.string(), ": not valid JSON: ", error.what());
    }
    if (!root.is_object())
        fail(Errc::BadAsset, file.string(), ": the top level is not an object");
    return root;
}

} // namespace lf::scene
