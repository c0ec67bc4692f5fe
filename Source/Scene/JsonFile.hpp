#pragma once
// Reading the small JSON files of captures and camera paths: the whole file as one JSON object, or an
// lf::Error naming the file ("path.json: not valid JSON: ..."). Callers name the fields in their own errors.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace lf::scene {

// `what` says what the file should be, for the error when it cannot be opened ("the camera path").
nlohmann::json readJsonObject(const std::filesystem::path& file, const std::string& what);

} // namespace lf::scene
