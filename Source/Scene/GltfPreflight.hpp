#pragma once
// Checks a glTF file before tinygltf parses it, so the common mistakes get an error that names the field:
// the JSON itself, asset.version, extensionsRequired, and external buffer and image files that are missing.
// Internal to the loader; messages do not repeat the file name (the loader prefixes it).
#include <filesystem>
#include <string>
#include <vector>

namespace lf::scene {

// Returns whether the file is a binary .glb (by its magic, not its name).
bool preflightGltf(const std::filesystem::path& file, const std::vector<std::string>& supportedRequired);

} // namespace lf::scene
