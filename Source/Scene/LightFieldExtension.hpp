#pragma once
// The LF_light_field glTF node extension (docs/gltf-extension.md, schema in
// docs/schema/LF_light_field.schema.json): where a light field asset is placed and how it is drawn.
#include "Scene/SceneModel.hpp"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <string>

namespace lf::scene {

inline constexpr const char* kLightFieldExtension = "LF_light_field";

// Parses one extension object. `field` is its path in the file ("nodes[3].extensions.LF_light_field") and
// starts every error message; `baseFolder` resolves a relative asset path. Unknown fields, wrong types,
// out-of-range values and a missing asset file are errors.
LightFieldPlacement parseLightFieldExtension(const nlohmann::json& value, const std::string& field,
                                             const std::filesystem::path& baseFolder);

const char* proxyKindName(ProxyKind kind);
const char* focusModeName(FocusMode mode);

} // namespace lf::scene
