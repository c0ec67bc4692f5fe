#pragma once
// Loading glTF 2.0 files (.gltf with external or embedded buffers and images, .glb) with tinygltf.
// Every problem (unreadable file, missing buffer or image, an unsupported required extension, a bad
// accessor, an invalid LF_light_field extension) throws lf::Error naming the file and the glTF field,
// e.g. "scene.gltf: images[2] (uri 'wood.png'): file not found".
#include "Scene/SceneModel.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace lf::scene {

// Extensions a file may list in extensionsRequired.
const std::vector<std::string>& supportedRequiredExtensions();

Scene loadGltf(const std::filesystem::path& file);

} // namespace lf::scene
